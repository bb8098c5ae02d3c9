// Loading the real game logs: summaries match the fixtures README, faults keep the
// valid prefix and say where they are.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

using test::fixture_path;

std::map<model::PlayMode, int> count_modes(const Timeline& t) {
  std::map<model::PlayMode, int> n;
  for (const auto& c : t.play_mode_changes()) ++n[c.mode];
  return n;
}

TEST(RcgReader, Game4ShortLoadsWithTheReadmeSummary) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const LoadResult r = load_rcg_file(fixture_path("game4_short_v6.rcg.gz"));
  ASSERT_FALSE(r.error.has_value()) << r.error->message;
  ASSERT_TRUE(r.timeline);
  const Timeline& t = *r.timeline;
  EXPECT_EQ(r.log_version, 6);
  EXPECT_TRUE(r.gzip);
  EXPECT_EQ(t.size(), 199u);
  EXPECT_EQ(t.key(0).cycle, 1);
  EXPECT_EQ(t.key(t.size() - 1).cycle, 200);
  EXPECT_EQ(t.play_mode_changes().size(), 6u);
  EXPECT_EQ(t.messages().size(), 1u);
  const auto teams = t.current_teams();
  EXPECT_EQ(teams[0].name, "NoCoachL");
  EXPECT_EQ(teams[1].name, "NoCoachR");
  EXPECT_EQ(teams[0].score, 0);
  EXPECT_EQ(teams[1].score, 0);
  EXPECT_EQ(t.play_mode_changes().back().mode, model::PlayMode::TimeOver);
  const GameParams p = t.params();
  EXPECT_EQ(p.player_types.size(), 18u);
  EXPECT_DOUBLE_EQ(p.server.get("half_time", 0), 10);
  EXPECT_EQ(p.server_strings.at("game_log_dir"), "/tmp/rcss/runs/gameN/logs");
}

TEST(RcgReader, Game1LoadsWithTheReadmeSummaryInsideTheMemoryBudget) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  const LoadResult r = load_rcg_file(fixture_path("game1_v6.rcg.gz"));
  ASSERT_FALSE(r.error.has_value()) << r.error->message;
  const Timeline& t = *r.timeline;
  EXPECT_EQ(t.size(), 8927u);
  EXPECT_EQ(r.text_bytes, 30634736u);
  EXPECT_EQ(t.key(0).cycle, 1);
  EXPECT_EQ(t.key(t.size() - 1).cycle, 8000);
  EXPECT_EQ(t.play_mode_changes().size(), 139u);
  EXPECT_EQ(t.params().player_types.size(), 18u);
  ASSERT_EQ(t.messages().size(), 1u);
  EXPECT_EQ(t.messages()[0].text, "(result 202612140402 HeliosNorth_4-vs-HeliosSouth_5)");
  const auto teams = t.current_teams();
  EXPECT_EQ(teams[0].name, "HeliosNorth");
  EXPECT_EQ(teams[1].name, "HeliosSouth");
  EXPECT_EQ(teams[0].score, 4);
  EXPECT_EQ(teams[1].score, 5);
  EXPECT_FALSE(teams[0].penalties);
  const auto modes = count_modes(t);
  EXPECT_EQ(modes.at(model::PlayMode::AfterGoal_Left), 4);
  EXPECT_EQ(modes.at(model::PlayMode::AfterGoal_Right), 5);
  EXPECT_EQ(modes.at(model::PlayMode::TimeOver), 1);
  // The last show carries the final score and time_over.
  const model::WorldState last = t.world(t.size() - 1);
  EXPECT_EQ(last.play_mode, model::PlayMode::TimeOver);
  EXPECT_EQ(last.teams[0].score, 4);
  EXPECT_EQ(last.teams[1].score, 5);
  // The budget: game1 in at most 12 MB, every show compact.
  EXPECT_LE(t.memory_bytes(), 12u * 1024 * 1024);
  EXPECT_EQ(t.uncompact_show_count(), 0u);
}

TEST(RcgReader, Game1SummaryIsWhatInfoReports) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  const LoadResult r = load_rcg_file(fixture_path("game1_v6.rcg.gz"));
  ASSERT_FALSE(r.error.has_value());
  const LogSummary s = summarize(*r.timeline);
  EXPECT_EQ(s.left_team, "HeliosNorth");
  EXPECT_EQ(s.right_team, "HeliosSouth");
  EXPECT_EQ(s.left_score, 4);
  EXPECT_EQ(s.right_score, 5);
  EXPECT_FALSE(s.left_penalties);
  EXPECT_EQ(s.shows, 8927u);
  EXPECT_EQ(s.first_cycle, 1);
  EXPECT_EQ(s.last_cycle, 8000);
  EXPECT_EQ(s.left_goals, 4);
  EXPECT_EQ(s.right_goals, 5);
  int lines = 0;
  for (const auto& [name, count] : s.play_modes) lines += count;
  EXPECT_EQ(lines, 139);  // the README's playmode line count
  EXPECT_EQ(s.play_modes.at("time_over"), 1);
  EXPECT_EQ(s.play_modes.count("before_kick_off"), 0u);  // logs skip it
}

TEST(RcgReader, PlainAndGzipGiveTheSameTimeline) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const LoadResult a = load_rcg_bytes(packed);
  const LoadResult b = load_rcg_bytes(plain);
  ASSERT_FALSE(a.error);
  ASSERT_FALSE(b.error);
  EXPECT_TRUE(a.gzip);
  EXPECT_FALSE(b.gzip);
  ASSERT_EQ(a.timeline->size(), b.timeline->size());
  for (std::size_t i = 0; i < a.timeline->size(); ++i)
    ASSERT_EQ(a.timeline->world(i), b.timeline->world(i)) << "show " << i;
}

TEST(RcgReader, ProgressReachesTheTotal) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  std::uint64_t last_done = 0, last_total = 0;
  int calls = 0;
  const LoadResult r = load_rcg_bytes(packed, [&](std::uint64_t done, std::uint64_t total) {
    EXPECT_GE(done, last_done);
    last_done = done;
    last_total = total;
    ++calls;
  });
  ASSERT_FALSE(r.error);
  EXPECT_GT(calls, 0);
  EXPECT_EQ(last_total, packed.size());
  EXPECT_EQ(last_done, packed.size());
}

TEST(RcgReader, TruncatedPlainLogKeepsItsValidPrefixAndSaysWhere) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const LoadResult full = load_rcg_bytes(plain);
  ASSERT_FALSE(full.error);
  // Line starts, to know which cuts fall inside a show line.
  std::vector<std::size_t> line_start{0};
  for (std::size_t i = 0; i < plain.size(); ++i)
    if (plain[i] == '\n') line_start.push_back(i + 1);
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(1, plain.size() - 2);
  for (int k = 0; k < 60; ++k) {
    const std::size_t cut = pick(rng);
    const LoadResult r = load_rcg_bytes(std::string_view(plain).substr(0, cut));
    ASSERT_TRUE(r.timeline);
    const auto it = std::upper_bound(line_start.begin(), line_start.end(), cut);
    const std::size_t line_index = static_cast<std::size_t>(it - line_start.begin()) - 1;  // 0-based
    // Cut at a line start, or just before a newline: every line read is whole.
    const bool whole_lines = line_start[line_index] == cut || plain[cut] == '\n';
    if (!whole_lines) {
      // A line cut in the middle cannot parse (every record ends with ')').
      ASSERT_TRUE(r.error) << "cut at " << cut;
      EXPECT_EQ(r.error->line, line_index + 1) << "cut at " << cut;
      EXPECT_EQ(r.error->byte_offset, line_start[line_index]) << "cut at " << cut;
      EXPECT_NE(r.error->message.find("line"), std::string::npos);
    }
    // Every show before the fault is there and equal to the full load.
    ASSERT_LE(r.timeline->size(), full.timeline->size());
    for (std::size_t i = 0; i < r.timeline->size(); i += 17)
      ASSERT_EQ(r.timeline->world(i), full.timeline->world(i));
  }
}

TEST(RcgReader, TruncatedGzipKeepsItsValidPrefix) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  const LoadResult full = load_rcg_bytes(packed);
  std::size_t previous = 0;
  for (std::size_t cut : {std::size_t{10}, std::size_t{100}, packed.size() / 4, packed.size() / 2,
                          packed.size() - 100, packed.size() - 1}) {
    const LoadResult r = load_rcg_bytes(std::string_view(packed).substr(0, cut));
    ASSERT_TRUE(r.error) << "cut at " << cut;
    // The fault is placed at the line being unpacked when the stream ran out.
    EXPECT_GE(r.error->line, 1u);
    EXPECT_NE(r.error->message.find("truncated"), std::string::npos) << r.error->message;
    ASSERT_LE(r.timeline->size(), full.timeline->size());
    EXPECT_GE(r.timeline->size(), previous);
    previous = r.timeline->size();
    if (r.timeline->size() > 0) {
      const std::size_t last = r.timeline->size() - 1;
      EXPECT_EQ(r.timeline->world(last), full.timeline->world(last));
    }
  }
  EXPECT_GT(previous, 150u);  // most of the log survives a cut near the end
}

TEST(RcgReader, CorruptedBytesNeverCrashAndKeepTheValidPrefix) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  const LoadResult full = load_rcg_bytes(plain);
  std::mt19937 rng(777);
  for (int k = 0; k < 40; ++k) {
    const bool use_gzip = k % 2 == 1;
    std::string bytes = use_gzip ? packed : plain;
    std::uniform_int_distribution<std::size_t> pos(0, bytes.size() - 1);
    const int flips = 1 + k % 5;
    std::size_t first = bytes.size();
    for (int f = 0; f < flips; ++f) {
      const std::size_t at = pos(rng);
      first = std::min(first, at);
      bytes[at] = static_cast<char>(bytes[at] ^ (1 << (rng() % 8)));
    }
    const LoadResult r = load_rcg_bytes(bytes);
    ASSERT_TRUE(r.timeline);
    ASSERT_LE(r.timeline->size(), full.timeline->size());
    if (!use_gzip) {
      // Every show on a line wholly before the first flipped byte is there, unchanged.
      std::size_t shows_before = 0;
      for (std::size_t at = 0; at < first;) {
        const std::size_t nl = plain.find('\n', at);
        if (nl == std::string::npos || nl >= first) break;
        if (plain.compare(at, 6, "(show ") == 0) ++shows_before;
        at = nl + 1;
      }
      ASSERT_GE(r.timeline->size(), shows_before) << "first flip at " << first;
      for (std::size_t i = 0; i < shows_before; i += 7)
        ASSERT_EQ(r.timeline->world(i), full.timeline->world(i));
      if (r.error) {
        EXPECT_LE(r.error->byte_offset, plain.size());
      }
    }
  }
}

TEST(RcgReader, MissingFileAndNonLogAreClearErrors) {
  const LoadResult missing = load_rcg_file("/nonexistent/dir/x.rcg");
  ASSERT_TRUE(missing.error);
  EXPECT_NE(missing.error->message.find("/nonexistent/dir/x.rcg"), std::string::npos);
  ASSERT_TRUE(missing.timeline);
  EXPECT_EQ(missing.timeline->size(), 0u);

  const LoadResult junk = load_rcg_bytes("hello\nworld\n");
  ASSERT_TRUE(junk.error);
  EXPECT_EQ(junk.error->line, 1u);

  // Binary logs are read (test_binary_log.cpp); a record cut short is a fault at its offset.
  for (const char version : {'\x02', '\x03'}) {
    const LoadResult cut = load_rcg_bytes(std::string("ULG") + version + std::string("\x00\x01", 2));
    ASSERT_TRUE(cut.error);
    EXPECT_EQ(cut.log_version, version);
    EXPECT_EQ(cut.error->byte_offset, 4u);
    EXPECT_NE(cut.error->message.find("cut"), std::string::npos) << cut.error->message;
  }

  const LoadResult empty = load_rcg_bytes("");
  EXPECT_TRUE(empty.error);
}

}  // namespace
}  // namespace monitor
