// Every line of every real .log and every .dcl record of the game5_debug fixture is read, and
// what the readers give agrees with the files (read independently here) at sample cycles.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "agentlog/agent_files.h"
#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "agentlog/debug_log.h"
#include "agentlog/debug_message.h"
#include "agentlog/log_search.h"
#include "tests/agentlog/agent_fixture.h"

using namespace agentlog;
using namespace agentlog_test;

namespace {

#define REQUIRE_FIXTURE() \
  if (!fixture_present()) GTEST_SKIP() << "game5_debug fixture absent (" << fixture_dir() << ")"

// The type letter of a line by a plain split on spaces: "C,S LEVEL TYPE ...".
char type_of(const std::string& line) {
  const auto a = line.find(' ');
  if (a == std::string::npos) return 0;
  const auto b = line.find(' ', a + 1);
  if (b == std::string::npos || b + 1 >= line.size()) return 0;
  return line[b + 1];
}

std::size_t occurrences(std::string_view text, std::string_view what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string_view::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(AgentLogFixture, EveryLineOfEveryLogIsRead) {
  REQUIRE_FIXTURE();
  std::uint64_t all_lines = 0;
  for (const std::string& player : players()) {
    SCOPED_TRACE(player);
    const std::string path = fixture_dir() + "/" + player + ".log.gz";
    const auto lines = split_lines(gunzip_file(path));
    ASSERT_GT(lines.size(), 10000u);
    std::map<char, std::uint64_t> by_type;
    for (const std::string& line : lines) ++by_type[type_of(line)];

    const DebugLog log = DebugLog::open(path);
    EXPECT_TRUE(log.issues().empty()) << describe(log.issues().kept().front());
    EXPECT_EQ(log.counts().lines, lines.size());
    EXPECT_EQ(log.counts().indexed, lines.size());
    EXPECT_EQ(log.counts().stray, 0u);
    EXPECT_EQ(log.counts().out_of_order, 0u);
    for (const auto& [type, n] : by_type) EXPECT_EQ(log.counts().by_type[static_cast<unsigned char>(type)], n) << type;

    std::uint64_t messages = 0, circles = 0, segments = 0, texts = 0, entry_lines = 0;
    for (const CycleEntry& entry : log.entries()) {
      const CycleData data = log.decode(entry);
      EXPECT_TRUE(data.issues.empty());
      entry_lines += entry.lines;
      messages += data.messages.size();
      for (const Shape& s : data.shapes) {
        circles += s.kind == ShapeKind::Circle;
        segments += s.kind == ShapeKind::Line;
        texts += s.kind == ShapeKind::Text;
      }
    }
    EXPECT_EQ(entry_lines, lines.size());
    EXPECT_EQ(messages, by_type['M']);
    EXPECT_EQ(circles, by_type['c']);
    EXPECT_EQ(segments, by_type['l']);
    EXPECT_EQ(texts, by_type['m']);
    EXPECT_EQ(messages + circles + segments + texts, lines.size());  // only M c l m occur
    // Cycles 0..300 all present; 68 has its 31 stopped steps (foul_charge_r).
    EXPECT_EQ(log.entries().back().time.cycle, 300);
    EXPECT_EQ(log.cycle_entries(68).size(), 31u);
    all_lines += lines.size();
  }
  // agent-debug.md: 896,037 M + 109,069 c + 1,168 l + 1,168 m lines over the 22 files.
  EXPECT_EQ(all_lines, 896037u + 109069u + 1168u + 1168u);
}

TEST(AgentLogFixture, MessagesAndShapesAgreeWithTheFileAtSampleCycles) {
  REQUIRE_FIXTURE();
  for (const std::string player : {"HeliosL-10", "HeliosR-10", "HeliosR-1"}) {
    SCOPED_TRACE(player);
    const bool right = player.starts_with("HeliosR");
    const std::string path = fixture_dir() + "/" + player + ".log.gz";
    const auto lines = split_lines(gunzip_file(path));
    const DebugLog log = DebugLog::open(path);
    for (const int cycle : {0, 1, 50, 68, 151, 299}) {
      SCOPED_TRACE(cycle);
      std::vector<std::string> texts;
      std::vector<std::array<double, 4>> circles;  // x y r, stopped
      std::vector<std::string> circle_colors;
      const std::string prefix = std::to_string(cycle) + ",";
      for (const std::string& line : lines) {
        if (!line.starts_with(prefix)) continue;
        int c = 0, s = 0, level = 0, used = 0;
        char type = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d %d %c%n", &c, &s, &level, &type, &used), 4);
        if (type == 'M') texts.push_back(line.substr(static_cast<std::size_t>(used) + 1));
        if (type == 'c') {
          double x = 0, y = 0, r = 0;
          int more = 0;
          ASSERT_EQ(std::sscanf(line.c_str() + used, " %lf %lf %lf%n", &x, &y, &r, &more), 3);
          circles.push_back({right ? -x : x, right ? -y : y, r, static_cast<double>(s)});
          circle_colors.push_back(line.substr(static_cast<std::size_t>(used + more) + 1));
        }
      }
      ASSERT_FALSE(texts.empty());
      CycleData data = log.decode_cycle(cycle);
      ASSERT_EQ(data.messages.size(), texts.size());
      for (std::size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(data.messages[i].text, texts[i]);
      std::vector<const Shape*> got;
      for (Shape& s : data.shapes) {
        to_server_frame(s, right ? model::Side::Right : model::Side::Left);
        if (s.kind == ShapeKind::Circle) got.push_back(&s);
      }
      ASSERT_EQ(got.size(), circles.size());
      for (std::size_t i = 0; i < circles.size(); ++i) {
        EXPECT_DOUBLE_EQ(got[i]->x, circles[i][0]);
        EXPECT_DOUBLE_EQ(got[i]->y, circles[i][1]);
        EXPECT_DOUBLE_EQ(got[i]->r, circles[i][2]);
        EXPECT_EQ(got[i]->stopped, static_cast<int>(circles[i][3]));
        EXPECT_EQ(got[i]->color, circle_colors[i]);
      }
    }
    // Both sides draw their goalie's home position at (-49, 0) in their own frame: in the
    // server's, the right side's is at +49.
    const CycleData first = log.decode_cycle(0);
    bool goalie_home = false;
    for (Shape s : first.shapes) {
      to_server_frame(s, right ? model::Side::Right : model::Side::Left);
      goalie_home |= s.kind == ShapeKind::Circle && s.x == (right ? 49.0 : -49.0) && s.y == 0 && s.r == 0.5;
    }
    EXPECT_TRUE(goalie_home);
  }
}

TEST(AgentLogFixture, LevelFilterAndSearch) {
  REQUIRE_FIXTURE();
  const std::string path = fixture_dir() + "/HeliosL-10.log.gz";
  const DebugLog log = DebugLog::open(path);
  const CycleData all = log.decode_cycle(50);
  const CycleData team = log.decode_cycle(50, 65536);
  ASSERT_FALSE(team.messages.empty());
  EXPECT_LT(team.messages.size(), all.messages.size());
  for (const Message& m : team.messages) EXPECT_NE(m.level & 65536u, 0u);
  // Search: the cycles where the raw file has the text in an M line.
  const auto lines = split_lines(gunzip_file(path));
  const std::string needle = "(updatePasser) no passer";
  std::vector<int> expected;
  for (const std::string& line : lines) {
    if (type_of(line) != 'M' || line.find(needle) == std::string::npos) continue;
    const int cycle = std::stoi(line);
    if (expected.empty() || expected.back() != cycle) expected.push_back(cycle);
  }
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(search_log(log, needle), expected);
  EXPECT_TRUE(search_log(log, needle, 65536).empty());  // that text is at PASS level only
  EXPECT_TRUE(search_log(log, "150,0 65536 M").empty());  // headers are not message text
  EXPECT_TRUE(search_log(log, "#000000").empty());        // nor are shape colours
}

TEST(AgentLogFixture, EveryDclRecordIsReadAndAgreesWithTheFile) {
  REQUIRE_FIXTURE();
  std::uint64_t records = 0;
  for (const std::string& player : players()) {
    SCOPED_TRACE(player);
    const std::string path = fixture_dir() + "/" + player + ".dcl.gz";
    const auto lines = split_lines(gunzip_file(path));
    std::vector<std::string> debug_lines;
    std::uint64_t steps = 0;
    for (const std::string& line : lines) {
      if (line.starts_with("%% debug [")) debug_lines.push_back(line);
      steps += line.starts_with("%% step ");
    }
    ASSERT_EQ(debug_lines.size() + steps, lines.size());
    const DclFile dcl = DclFile::open(path);
    EXPECT_TRUE(dcl.issues().empty()) << describe(dcl.issues().kept().front());
    EXPECT_EQ(dcl.counts().lines, lines.size());
    EXPECT_EQ(dcl.counts().step_lines, steps);
    ASSERT_EQ(dcl.records().size(), debug_lines.size());
    const bool right = player.starts_with("HeliosR");
    ASSERT_EQ(side_from_dcl(dcl), right ? model::Side::Right : model::Side::Left);
    for (std::size_t i = 0; i < debug_lines.size(); ++i) {
      const DclRecord& record = dcl.records()[i];
      const std::string_view raw = debug_lines[i];
      const DebugView view = dcl.decode(record);
      ASSERT_EQ(view.skipped_tokens, 0u) << view.first_problem;
      EXPECT_EQ(view.format_version, 5);
      ASSERT_TRUE(view.has_time);
      EXPECT_EQ(view.time, record.time);
      EXPECT_EQ(view.teammates.size(), occurrences(raw, " (t "));
      EXPECT_EQ(view.opponents.size(), occurrences(raw, " (o "));
      EXPECT_EQ(view.unknown.size(), occurrences(raw, " (ut ") + occurrences(raw, " (uo ") + occurrences(raw, " (u "));
      EXPECT_EQ(view.shapes.size(), occurrences(raw, " (line ") + occurrences(raw, " (tri ") +
                                        occurrences(raw, " (rect ") + occurrences(raw, " (circle "));
      EXPECT_EQ(view.self.has_value(), raw.find(" (s ") != std::string_view::npos);
      EXPECT_EQ(view.say.has_value(), raw.find(" (say \"") != std::string_view::npos);
      EXPECT_EQ(view.hear.size(), occurrences(raw, " (hear ") == 0 ? 0u : occurrences(raw, "\")(") + 1);
      if (view.self) {
        // The self token, read here with sscanf, and turned to the server's frame.
        char side = 0;
        int unum = 0, type = 0;
        double x, y, vx, vy, body, neck;
        const auto at = raw.find(" (s ");
        ASSERT_EQ(std::sscanf(raw.data() + at, " (s %c %d %d %lf %lf %lf %lf %lf %lf", &side, &unum, &type, &x, &y,
                              &vx, &vy, &body, &neck), 9);
        DebugView server = view;
        to_server_frame(server, right ? model::Side::Right : model::Side::Left);
        EXPECT_EQ(server.self->side, right ? 'r' : 'l');
        EXPECT_EQ(server.self->unum, std::stoi(player.substr(8)));
        EXPECT_DOUBLE_EQ(server.self->pos.x(), right ? -x : x);
        EXPECT_DOUBLE_EQ(server.self->pos.y(), right ? -y : y);
        EXPECT_NEAR(server.self->body, normalize_degrees(right ? body + 180 : body), 1e-9);
        EXPECT_DOUBLE_EQ(server.self->neck, neck);
      }
    }
    records += debug_lines.size();
  }
  EXPECT_GT(records, 22u * 300u);
}

TEST(AgentLogFixture, RightSideSampleMatchesTheDocumentedRecord) {
  REQUIRE_FIXTURE();
  // agent-debug.md 3.5: cycle 50, HeliosR-10 writes (s r 10 10 2.23 19.69 0 0 -107 -15 ...),
  // and the game log has (r 10) at (-2.2435, -19.6604), body 73.399.
  const DclFile dcl = DclFile::open(fixture_dir() + "/HeliosR-10.dcl.gz");
  const auto records = dcl.cycle_records(50);
  ASSERT_EQ(records.size(), 1u);
  DebugView view = dcl.decode(records[0]);
  ASSERT_TRUE(view.self);
  EXPECT_DOUBLE_EQ(view.self->pos.x(), 2.23);
  to_server_frame(view, model::Side::Right);
  EXPECT_DOUBLE_EQ(view.self->pos.x(), -2.23);
  EXPECT_DOUBLE_EQ(view.self->pos.y(), -19.69);
  EXPECT_DOUBLE_EQ(view.self->body, 73.0);
  EXPECT_DOUBLE_EQ(view.self->neck, -15.0);
  EXPECT_EQ(dcl.cycle_records(68).size(), 31u);  // 68,0 ... 68,30
}

TEST(AgentLogFixture, EveryDebugServerDatagramParses) {
  REQUIRE_FIXTURE();
  const std::string raw = gunzip_file(fixture_dir() + "/game5_debugserver.bin.gz");
  ASSERT_FALSE(raw.empty());
  std::size_t datagrams = 0, with_self = 0;
  for (std::size_t at = 0; at + 4 <= raw.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    ASSERT_LE(at + 4 + len, raw.size());
    const std::string_view datagram(raw.data() + at + 4, len);
    at += 4 + len;
    ++datagrams;
    ASSERT_EQ(datagram.back(), '\0');
    const DebugView view = parse_debug_message(datagram);
    ASSERT_EQ(view.skipped_tokens, 0u) << view.first_problem;
    ASSERT_TRUE(view.has_time);
    with_self += view.self.has_value();
  }
  EXPECT_EQ(datagrams, 9913u);
  EXPECT_EQ(with_self, 9913u - 22u);  // agent-debug.md 4: 22 datagrams with no self
}

TEST(AgentLogFixture, FindsAndOpensTheDirectory) {
  REQUIRE_FIXTURE();
  std::vector<std::string> ignored;
  const auto files = find_agent_files({fixture_dir()}, ignored);
  ASSERT_EQ(files.size(), 22u);
  for (const AgentFiles& f : files) {
    EXPECT_FALSE(f.log_path.empty());
    EXPECT_FALSE(f.dcl_path.empty());
  }
  EXPECT_EQ(ignored.size(), 3u);  // the game log and the capture's two files
  std::vector<std::string> paths;
  for (const AgentFiles& f : files) paths.push_back(f.log_path);
  const auto logs = open_logs(paths, 2);
  ASSERT_EQ(logs.size(), 22u);
  std::vector<const DebugLog*> view;
  for (const auto& log : logs) {
    EXPECT_TRUE(log->issues().empty());
    view.push_back(log.get());
  }
  const auto hits = search_logs(view, "(updatePasser) no passer");
  EXPECT_FALSE(hits.empty());
  std::size_t single = 0;
  for (std::size_t i = 0; i < logs.size(); ++i) single += search_log(*logs[i], "(updatePasser) no passer").size();
  EXPECT_EQ(hits.size(), single);
}

TEST(AgentLogFixture, BigGzipIsSpilledToAMappedTempFile) {
  REQUIRE_FIXTURE();
  const std::string path = fixture_dir() + "/HeliosR-2.log.gz";
  const std::string expected = gunzip_file(path);
  std::string error;
  const SourceBytes small = SourceBytes::open(path, error);  // 3.3 MB: kept in memory
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_FALSE(small.mapped());
  EXPECT_EQ(small.view(), expected);
  const SourceBytes spilled = SourceBytes::open(path, error, 1 << 20);  // as a full game's would be
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_TRUE(spilled.mapped());
  EXPECT_EQ(spilled.view(), expected);
  // A cut .gz keeps its inflated prefix and says where it stopped.
  std::ifstream in(path, std::ios::binary);
  const std::string packed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut_path = std::filesystem::temp_directory_path() / "fieldlens_agentlog_cut.log.gz";
  std::ofstream(cut_path, std::ios::binary) << packed.substr(0, packed.size() / 2);
  const DebugLog cut = DebugLog::open(cut_path.string());
  std::filesystem::remove(cut_path);
  ASSERT_FALSE(cut.issues().empty());
  EXPECT_NE(cut.issues().kept().back().what.find("gzip data cut after"), std::string::npos);
  EXPECT_GT(cut.entries().size(), 100u);
  EXPECT_EQ(std::string_view(expected).substr(0, cut.bytes().size()), cut.bytes());
}
