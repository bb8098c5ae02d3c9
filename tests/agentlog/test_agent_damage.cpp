// Damaged real logs (cut, flipped bytes, a 1 MB line, binary noise, a restarted agent's
// second run appended): each gives issues that name the file, line and byte offset, and
// everything valid is kept.
#include <gtest/gtest.h>

#include <random>

#include "agentlog/dcl_file.h"
#include "agentlog/debug_log.h"
#include "tests/agentlog/agent_fixture.h"

using namespace agentlog;
using namespace agentlog_test;

namespace {

class AgentLogDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fixture_present()) GTEST_SKIP() << "game5_debug fixture absent (" << fixture_dir() << ")";
    text_ = gunzip_file(fixture_dir() + "/HeliosR-7.log.gz");
    dcl_ = gunzip_file(fixture_dir() + "/HeliosR-7.dcl.gz");
    whole_ = std::make_unique<DebugLog>(DebugLog::from_bytes("whole.log", SourceBytes::from_text(text_)));
    ASSERT_TRUE(whole_->issues().empty());
  }
  static DebugLog read(const std::string& name, const std::string& text) {
    return DebugLog::from_bytes(name, SourceBytes::from_text(text));
  }
  // The byte where cycle `cycle`'s first line starts.
  std::size_t start_of(int cycle) const { return static_cast<std::size_t>(whole_->cycle_entries(cycle)[0].offset); }
  // Every entry of `log` before `cycle` decodes as in the whole file.
  void expect_same_before(const DebugLog& log, int cycle) const {
    for (const CycleEntry& e : whole_->entries()) {
      if (e.time.cycle >= cycle) break;
      const auto got = log.cycle_entries(e.time.cycle);
      ASSERT_FALSE(got.empty()) << e.time.cycle;
      EXPECT_EQ(log.decode_cycle(e.time.cycle).messages.size(), whole_->decode_cycle(e.time.cycle).messages.size());
    }
  }
  std::string text_, dcl_;
  std::unique_ptr<DebugLog> whole_;
};

}  // namespace

TEST_F(AgentLogDamage, CutInTheMiddleOfALine) {
  const std::size_t cut = start_of(150) + 7;  // inside the header of 150's first line
  const DebugLog log = read("cut.log", text_.substr(0, cut));
  // Two issues about the cut line: it has no newline, and no whole header (so it is joined,
  // as text, to the message before it).
  ASSERT_EQ(log.issues().total(), 2u);
  for (const ReadIssue& issue : log.issues().kept()) {
    EXPECT_EQ(issue.file, "cut.log");
    EXPECT_EQ(issue.offset, start_of(150));
    EXPECT_EQ(issue.line, whole_->cycle_entries(150)[0].first_line);
    EXPECT_NE(describe(issue).find("cut.log:" + std::to_string(issue.line) + " (byte " + std::to_string(cut - 7) + ")"),
              std::string::npos);
  }
  EXPECT_NE(log.issues().kept()[0].what.find("no newline"), std::string::npos);
  EXPECT_EQ(log.entries().back().time.cycle, 149);
  expect_same_before(log, 150);
}

TEST_F(AgentLogDamage, FlippedBytesInHeadersAndShapes) {
  std::string text = text_;
  // Cycle 100's second line loses its header; a circle of cycle 120 loses its radius.
  const std::size_t second = text.find('\n', start_of(100)) + 1;
  text[second] = 'x';
  const std::size_t circle = text.find(" c ", start_of(120));
  ASSERT_NE(circle, std::string::npos);
  const std::size_t circle_line_end = text.find('\n', circle);
  text.replace(circle + 3, circle_line_end - circle - 3, "-1.0 2.0 nan #ff0000");
  const DebugLog log = read("flipped.log", text);
  ASSERT_EQ(log.issues().total(), 1u);
  EXPECT_EQ(log.issues().kept()[0].offset, second);
  EXPECT_EQ(log.counts().stray, 1u);
  EXPECT_EQ(log.entries().size(), whole_->entries().size());
  // The header-less line is joined to the message before it (it was a message line).
  const CycleData c100 = log.decode_cycle(100);
  EXPECT_EQ(c100.messages.size() + 1, whole_->decode_cycle(100).messages.size());
  EXPECT_EQ(c100.stray_joined, 1u);
  const CycleData c120 = log.decode_cycle(120);
  ASSERT_EQ(c120.issues.total(), 1u);
  EXPECT_NE(c120.issues.kept()[0].what.find("non-finite"), std::string::npos);
  EXPECT_EQ(c120.shapes.size() + 1, whole_->decode_cycle(120).shapes.size());
  EXPECT_EQ(c120.messages.size(), whole_->decode_cycle(120).messages.size());
}

TEST_F(AgentLogDamage, OneMegabyteLines) {
  std::string text = text_;
  const std::string big_message = "200,0 65536 M " + std::string(1 << 20, 'a') + "\n";
  const std::string big_noise = std::string(1 << 20, 'z') + "\n";
  text.insert(start_of(201), big_message + big_noise);
  const DebugLog log = read("long.log", text);
  ASSERT_EQ(log.issues().total(), 1u);  // the header-less megabyte
  EXPECT_EQ(log.issues().kept()[0].offset, start_of(201) + big_message.size());
  const CycleData c200 = log.decode_cycle(200);
  ASSERT_EQ(c200.messages.size(), whole_->decode_cycle(200).messages.size() + 1);
  EXPECT_EQ(c200.messages.back().text.size(), (1u << 20) + 1 + (1u << 20));  // the noise joined to it
  EXPECT_EQ(log.decode_cycle(201).messages.size(), whole_->decode_cycle(201).messages.size());
}

TEST_F(AgentLogDamage, BinaryNoiseInTheMiddle) {
  std::string text = text_;
  std::mt19937 rng(15);
  std::string noise(64 << 10, '\0');
  for (char& c : noise) c = static_cast<char>(rng());
  noise = "\n" + noise + "\n";  // on its own lines
  text.insert(start_of(180), noise);
  const DebugLog log = read("noise.log", text);
  EXPECT_GT(log.issues().total(), 10u);
  EXPECT_LE(log.issues().kept().size(), IssueList::kMaxKept);
  expect_same_before(log, 179);
  // After the noise the file's times go on: every later cycle is indexed as before.
  for (int cycle = 180; cycle <= 300; ++cycle) {
    ASSERT_EQ(log.cycle_entries(cycle).size(), whole_->cycle_entries(cycle).size()) << cycle;
    EXPECT_EQ(log.decode_cycle(cycle).messages.size(), whole_->decode_cycle(cycle).messages.size()) << cycle;
  }
}

TEST_F(AgentLogDamage, RestartedAgentAppendsASecondRun) {
  const std::string text = text_ + text_.substr(0, start_of(40));
  const DebugLog log = read("twice.log", text);
  ASSERT_GE(log.issues().total(), 1u);
  EXPECT_NE(log.issues().kept()[0].what.find("goes back"), std::string::npos);
  EXPECT_EQ(log.issues().kept()[0].offset, text_.size());
  EXPECT_EQ(log.entries().size(), whole_->entries().size());
  EXPECT_EQ(log.counts().lines, whole_->counts().lines + whole_->cycle_entries(39).back().first_line +
                                    whole_->cycle_entries(39).back().lines - 1);
}

TEST_F(AgentLogDamage, DamagedDclKeepsTheValidRecords) {
  std::string text = dcl_;
  const std::size_t n_whole = DclFile::from_bytes("d.dcl", SourceBytes::from_text(dcl_)).records().size();
  // A record cut before its ']', a garbage line, an unbalanced token, then a cut at the end.
  const std::size_t rec100 = text.find("%% debug [((debug (format-version 5)) (time 100,0)");
  ASSERT_NE(rec100, std::string::npos);
  const std::size_t end100 = text.find('\n', rec100);
  text.replace(rec100 + 60, end100 - rec100 - 60, "");  // drops the rest, the ']' included
  const std::size_t rec200 = text.find("(time 200,0)");
  text.insert(rec200 + 12, " (s r 1 2 3");  // never closed: the reader resyncs
  text.insert(text.find("%% step 150"), "\x01\x02 noise\n");
  text.resize(text.size() - 20);
  const DclFile dcl = DclFile::from_bytes("damaged.dcl", SourceBytes::from_text(text));
  EXPECT_EQ(dcl.records().size(), n_whole - 2);  // 100,0 and the cut last record
  ASSERT_GE(dcl.issues().total(), 3u);
  EXPECT_EQ(dcl.issues().kept()[0].offset, rec100);
  EXPECT_NE(dcl.issues().kept()[0].what.find("']'"), std::string::npos);
  EXPECT_NE(describe(dcl.issues().kept()[1]).find("damaged.dcl:"), std::string::npos);
  const auto r200 = dcl.cycle_records(200);
  ASSERT_EQ(r200.size(), 1u);
  const DebugView v = dcl.decode(r200[0]);
  EXPECT_GE(v.skipped_tokens, 1u);
  EXPECT_FALSE(v.first_problem.empty());
  EXPECT_TRUE(v.ball.has_value());  // what came after the bad token is kept
  EXPECT_FALSE(v.message.empty());
}

TEST_F(AgentLogDamage, HostileMessageKeepsWhatCameBeforeAndStops) {
  const DclFile dcl = DclFile::from_bytes("d.dcl", SourceBytes::from_text(dcl_));
  const std::string real(dcl.text(dcl.cycle_records(120)[0]));
  // A megabyte of unclosed tokens after the ball: every resync would scan to the end again.
  const std::size_t ball = real.find(" (b ");
  const std::size_t after_ball = real.find("\"))", ball) + 3;  // past the ball's comment
  ASSERT_GT(after_ball, ball);
  std::string hostile = real.substr(0, after_ball);
  while (hostile.size() < (1u << 20)) hostile += " (\"x";
  const DebugView view = parse_debug_message(hostile);
  EXPECT_TRUE(view.self.has_value());
  EXPECT_TRUE(view.ball.has_value());
  EXPECT_EQ(view.time, (LogTime{120, 0}));
  EXPECT_LE(view.skipped_tokens, 40u);  // bounded resyncs, then one "the rest skipped"
  EXPECT_FALSE(view.first_problem.empty());
}
