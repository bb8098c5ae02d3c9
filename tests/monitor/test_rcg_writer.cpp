// Writing a timeline back as a v6 log and reading it again gives an equal timeline.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <thread>

#include "monitor/message_decoder.h"
#include "monitor/rcg_reader.h"
#include "monitor/rcg_writer.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

using test::expect_equal_timelines;

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("fieldlens_" + std::to_string(::getpid()) + "_" + name);
}

TEST(RcgWriter, Game4RoundTripsThroughPlainTextAndGzip) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const LoadResult first = load_rcg_file(test::fixture_path("game4_short_v6.rcg.gz"));
  ASSERT_FALSE(first.error.has_value());
  std::ostringstream out;
  ASSERT_TRUE(write_rcg(*first.timeline, out));
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, 5), "ULG6\n");
  const LoadResult second = load_rcg_bytes(text);
  ASSERT_FALSE(second.error.has_value()) << second.error->message;
  EXPECT_EQ(second.log_version, 6);
  expect_equal_timelines(*first.timeline, *second.timeline);
  // Show lines come out as the server printed them (shortest numbers, hex state).
  const std::string original = test::gunzip_file(test::fixture_path("game4_short_v6.rcg.gz"));
  const std::size_t a = original.find("\n(show 50 ");
  const std::size_t b = text.find("\n(show 50 ");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(original.substr(a, original.find('\n', a + 1) - a), text.substr(b, text.find('\n', b + 1) - b));

  const auto path = temp_file("game4_roundtrip.rcg.gz");
  std::string error;
  ASSERT_TRUE(write_rcg(*first.timeline, path.string(), true, &error)) << error;
  const LoadResult third = load_rcg_file(path.string());
  std::filesystem::remove(path);
  ASSERT_FALSE(third.error.has_value()) << third.error->message;
  EXPECT_TRUE(third.gzip);
  expect_equal_timelines(*first.timeline, *third.timeline);
}

TEST(RcgWriter, Game1RoundTrips) {
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  const LoadResult first = load_rcg_file(test::fixture_path("game1_v6.rcg.gz"));
  ASSERT_FALSE(first.error.has_value());
  std::ostringstream out;
  ASSERT_TRUE(write_rcg(*first.timeline, out));
  const LoadResult second = load_rcg_bytes(out.str());
  ASSERT_FALSE(second.error.has_value()) << second.error->message;
  expect_equal_timelines(*first.timeline, *second.timeline);
}

// The recorder's use: sync() repeatedly while a monitor stream arrives.
TEST(RcgWriter, IncrementalSyncWhileShowsArriveEqualsOneShotWrite) {
  FIELDLENS_REQUIRE_FIXTURE("game4_nocoach_commands_monitor_v5.bin.gz");
  const auto datagrams = test::capture_datagrams("game4_nocoach_commands_monitor_v5.bin.gz");
  Timeline live;
  const auto path = temp_file("incremental.rcg");
  RcgWriter writer;
  ASSERT_TRUE(writer.open(path.string(), false)) << writer.error();
  std::size_t k = 0;
  for (const std::string& d : datagrams) {
    apply_datagram(d, live);
    if (++k % 7 == 0 && live.params().player_types.size() == 18) {
      ASSERT_TRUE(writer.sync(live));
    }
  }
  ASSERT_TRUE(writer.sync(live));
  ASSERT_TRUE(writer.close());
  EXPECT_EQ(writer.shows_written(), live.size());
  const LoadResult back = load_rcg_file(path.string());
  std::filesystem::remove(path);
  ASSERT_FALSE(back.error.has_value()) << back.error->message;
  ASSERT_EQ(back.timeline->size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) ASSERT_EQ(back.timeline->world(i), live.world(i)) << i;
  EXPECT_EQ(back.timeline->messages().size(), live.messages().size());
  EXPECT_EQ(back.timeline->play_mode_changes(), live.play_mode_changes());
}

// A recorder may sync before the server has sent every player_type (or its params):
// the late ones must still reach the file, after the shows already written.
TEST(RcgWriter, SyncBeforeAllPlayerTypesArrivedStillWritesTheLateOnes) {
  FIELDLENS_REQUIRE_FIXTURE("game4_nocoach_commands_monitor_v5.bin.gz");
  const auto datagrams = test::capture_datagrams("game4_nocoach_commands_monitor_v5.bin.gz");
  Timeline live;
  std::ostringstream out;
  RcgWriter writer;
  ASSERT_TRUE(writer.open_stream(out));
  ASSERT_TRUE(writer.sync(live));  // nothing known yet: only the header
  std::size_t synced_short = 0;
  for (const std::string& d : datagrams) {
    apply_datagram(d, live);
    if (live.params().player_types.size() < 18) ++synced_short;
    ASSERT_TRUE(writer.sync(live));
  }
  ASSERT_TRUE(writer.close());
  ASSERT_GT(synced_short, 0u);
  ASSERT_EQ(live.params().player_types.size(), 18u);
  const LoadResult back = load_rcg_bytes(out.str());
  ASSERT_FALSE(back.error.has_value()) << back.error->message;
  EXPECT_EQ(back.timeline->params(), live.params());
  ASSERT_EQ(back.timeline->size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) ASSERT_EQ(back.timeline->world(i), live.world(i)) << i;
}

// Late params written after shows: a hand-built timeline where the server_param, the
// player_param and a player_type come only after the first show was synced.
TEST(RcgWriter, ParamsArrivingAfterTheFirstShowAreWrittenWhenTheyAppear) {
  Timeline live;
  model::WorldState w;
  w.cycle = 1;
  live.append_show(w);
  std::ostringstream out;
  RcgWriter writer;
  ASSERT_TRUE(writer.open_stream(out));
  ASSERT_TRUE(writer.sync(live));
  ASSERT_EQ(apply_datagram("(server_param (goal_width 14.02)(log_dir \"/tmp\"))", live).kind,
            DecodeOutcome::Params);
  ASSERT_EQ(apply_datagram("(player_param (player_types 18))", live).kind, DecodeOutcome::Params);
  ASSERT_EQ(apply_datagram("(player_type (id 2)(player_speed_max 1.2)(player_decay 0.4))", live).kind,
            DecodeOutcome::PlayerType);
  w.cycle = 2;
  live.append_show(w);
  ASSERT_TRUE(writer.sync(live));
  // and one that fills a gap the first left
  ASSERT_EQ(apply_datagram("(player_type (id 0)(player_speed_max 1.05))", live).kind,
            DecodeOutcome::PlayerType);
  ASSERT_TRUE(writer.sync(live));
  ASSERT_TRUE(writer.sync(live));  // nothing new: nothing written twice
  ASSERT_TRUE(writer.close());
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, 5), "ULG6\n");
  std::size_t server_lines = 0;
  for (std::size_t at = text.find("(server_param"); at != std::string::npos;
       at = text.find("(server_param", at + 1))
    ++server_lines;
  EXPECT_EQ(server_lines, 1u);
  const LoadResult back = load_rcg_bytes(text);
  ASSERT_FALSE(back.error.has_value()) << back.error->message;
  EXPECT_EQ(back.timeline->params(), live.params());
  EXPECT_EQ(back.timeline->size(), 2u);
}

TEST(RcgWriter, UnwritablePathIsAnError) {
  RcgWriter w;
  EXPECT_FALSE(w.open("/nonexistent/dir/out.rcg", false));
  EXPECT_NE(w.error().find("/nonexistent/dir/out.rcg"), std::string::npos);
  Timeline t;
  std::string error;
  EXPECT_FALSE(write_rcg(t, "/nonexistent/dir/out.rcg.gz", true, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace monitor
