// GameBoundary and show_facts on real captures: one capture is one game; two played one
// after the other are two, for the reason that applies; copies and late shows are told
// apart from the server's own repeats. LiveGames and numbered_log_path beside them.
#include <gtest/gtest.h>

#include <map>

#include "monitor/capture_file.h"
#include "monitor/game_boundary.h"
#include "monitor/live_games.h"
#include "monitor/message_decoder.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

namespace monitor {
namespace {

using testing::fixture_path;


std::vector<ShowFacts> facts_of(const std::vector<CaptureRecord>& records) {
  std::vector<ShowFacts> out;
  for (const auto& r : records)
    if (auto f = show_facts(r.bytes)) out.push_back(*f);
  return out;
}

// Feeds every show; returns the verdicts that were not SameGame, with their show index.
std::vector<std::pair<std::size_t, GameVerdict>> feed(GameBoundary& b, const std::vector<ShowFacts>& shows,
                                                     std::size_t first_index = 0) {
  std::vector<std::pair<std::size_t, GameVerdict>> out;
  for (std::size_t i = 0; i < shows.size(); ++i) {
    GameVerdict v = b.on_show(shows[i]);
    if (v.kind != GameVerdict::SameGame) out.emplace_back(first_index + i, std::move(v));
  }
  return out;
}

// show_facts agrees with the full decode on every show of every protocol.
class ShowFactsOfCapture : public ::testing::TestWithParam<const char*> {};

TEST_P(ShowFactsOfCapture, AgreeWithTheDecodedTimeline) {
  const std::string name = std::string(GetParam()) + ".bin.gz";
  REQUIRE_SHARED_CAPTURE(records, name);
  const auto timeline = testing::decode_straight(*records);
  const std::vector<ShowFacts> facts = facts_of(*records);
  ASSERT_EQ(facts.size(), timeline->size());
  for (std::size_t i = 0; i < facts.size(); ++i) {
    const model::WorldState w = timeline->world(i);
    ASSERT_EQ(facts[i].cycle, w.cycle) << i;
    ASSERT_EQ(facts[i].play_mode, w.play_mode) << i;
    ASSERT_EQ(facts[i].left_team, w.teams[0].name) << i;
    ASSERT_EQ(facts[i].right_team, w.teams[1].name) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ShowFactsOfCapture,
                         ::testing::Values("game4_nocoach_commands_monitor_v5", "game3_commands_monitor_v3",
                                           "game1_monitor_v1_first300", "game1_monitor_v2_first300",
                                           "nogame_mixed_monitor_v4"));

TEST(ShowFacts, NothingForOtherMessagesACutShowOrShowsRunTogether) {
  REQUIRE_SHARED_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  EXPECT_FALSE(show_facts((*records)[0].bytes));  // server_param
  const std::string& show = (*records)[40].bytes;
  const std::string& next = (*records)[41].bytes;
  ASSERT_TRUE(show.starts_with("(show ") && next.starts_with("(show "));
  EXPECT_TRUE(show_facts(show));
  EXPECT_FALSE(show_facts(show.substr(0, show.size() / 2)));
  EXPECT_FALSE(show_facts(show.substr(0, show.find("(tm ") + 6)));
  EXPECT_FALSE(show_facts(show + next));
  EXPECT_FALSE(show_facts(show.substr(0, show.size() - 1) + next));  // without the NUL between
  EXPECT_FALSE(show_facts(""));
}

TEST(GameBoundary, OneCaptureIsOneGame) {
  for (const char* name : {"game4_nocoach_commands_monitor_v5.bin.gz", "game1_monitor_v5.bin.gz",
                           "game2_monitor_v4.bin.gz", "game1_monitor_v2_first300.bin.gz"}) {
    const auto* records = testing::shared_capture(name);
    if (!records) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR";
    GameBoundary b;
    EXPECT_FALSE(b.on_handshake().new_game()) << name;  // the first connect
    const auto verdicts = feed(b, facts_of(*records));
    EXPECT_TRUE(verdicts.empty()) << name << ": show " << verdicts.front().first << " "
                                  << verdicts.front().second.reason;
  }
}

// The case: game A stopped mid-way, then a new server's game from cycle 0.
TEST(GameBoundary, TheCycleGoingBackStartsANewGame) {
  REQUIRE_SHARED_CAPTURE(a, "game1_monitor_v5.bin.gz");
  REQUIRE_SHARED_CAPTURE(b, "game4_nocoach_commands_monitor_v5.bin.gz");
  std::vector<ShowFacts> first;
  for (const ShowFacts& f : facts_of(*a))
    if (f.cycle <= 97) first.push_back(f);
  const int stopped_at = first.back().cycle;
  ASSERT_EQ(stopped_at, 97);
  GameBoundary boundary;
  EXPECT_TRUE(feed(boundary, first).empty());
  const auto verdicts = feed(boundary, facts_of(*b), first.size());
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].first, first.size());  // the second game's first show
  EXPECT_EQ(verdicts[0].second.kind, GameVerdict::NewGame);
  EXPECT_EQ(verdicts[0].second.previous_cycle, stopped_at);
  EXPECT_EQ(verdicts[0].second.reason, "the cycle went back from " + std::to_string(stopped_at) + " to 0");
}

TEST(GameBoundary, AHandshakeAfterShowsStartsANewGameBeforeItsFirstShow) {
  REQUIRE_SHARED_CAPTURE(a, "game4_nocoach_commands_monitor_v5.bin.gz");
  std::vector<ShowFacts> shows = facts_of(*a);
  GameBoundary b;
  EXPECT_FALSE(b.on_handshake().new_game());
  EXPECT_FALSE(b.on_handshake().new_game());  // retried before any show: still the first game
  shows.resize(100);
  EXPECT_TRUE(feed(b, shows).empty());
  const GameVerdict v = b.on_handshake();
  EXPECT_TRUE(v.new_game());
  EXPECT_EQ(v.previous_cycle, shows.back().cycle);
  EXPECT_NE(v.reason.find("handshake"), std::string::npos) << v.reason;
  // The same capture again from cycle 0: its shows all belong to the new game.
  EXPECT_TRUE(feed(b, facts_of(*a)).empty());
}

// game1 to cycle 100, then game2 from cycle 150 on: the cycle goes on, the names change.
TEST(GameBoundary, OtherTeamNamesStartANewGame) {
  REQUIRE_SHARED_CAPTURE(a, "game1_monitor_v5.bin.gz");
  REQUIRE_SHARED_CAPTURE(b, "game2_monitor_v4.bin.gz");
  std::vector<ShowFacts> first, second;
  for (const ShowFacts& f : facts_of(*a))
    if (f.cycle <= 100) first.push_back(f);
  for (const ShowFacts& f : facts_of(*b))
    if (f.cycle >= 150) second.push_back(f);
  GameBoundary boundary;
  EXPECT_TRUE(feed(boundary, first).empty());
  const auto verdicts = feed(boundary, second);
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].first, 0u);
  EXPECT_EQ(verdicts[0].second.reason,
            "the teams changed from HeliosNorth vs HeliosSouth to HeliosEast vs HeliosWest");
}

// A monitor connected before the teams: names appear (empty before), same game.
TEST(GameBoundary, NamesAppearingAreTheSameGame) {
  REQUIRE_SHARED_CAPTURE(empty, "nogame_mixed_monitor_v5.bin.gz");
  REQUIRE_SHARED_CAPTURE(game, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::vector<ShowFacts> before = facts_of(*empty);
  ASSERT_FALSE(before.empty());
  ASSERT_TRUE(before[0].left_team.empty());
  GameBoundary b;
  EXPECT_TRUE(feed(b, before).empty());
  EXPECT_TRUE(feed(b, facts_of(*game)).empty());
}

TEST(GameBoundary, CopiesOfPlayOnShowsAndLateShowsAreToldApart) {
  REQUIRE_SHARED_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::vector<ShowFacts> shows = facts_of(*records);
  // The first run of three play_on shows (cycles k, k+1, k+2).
  const auto play_on = [&](std::size_t i) { return shows[i].play_mode == model::PlayMode::PlayOn; };
  std::size_t k = 0;
  while (k + 2 < shows.size() && !(play_on(k) && play_on(k + 1) && play_on(k + 2))) ++k;
  ASSERT_LT(k + 2, shows.size());
  GameBoundary b;
  for (std::size_t i = 0; i <= k; ++i) b.on_show(shows[i]);
  EXPECT_EQ(b.on_show(shows[k]).kind, GameVerdict::Duplicate);
  EXPECT_EQ(b.on_show(shows[k + 2]).kind, GameVerdict::SameGame);  // k+1 overtaken by k+2
  EXPECT_EQ(b.on_show(shows[k + 1]).kind, GameVerdict::Late);
  EXPECT_EQ(b.on_show(shows[k + 2]).kind, GameVerdict::Duplicate);  // late ones changed nothing

  // The server's own repeats (time_over at 200, byte for byte the same) are kept.
  GameBoundary all;
  const auto verdicts = feed(all, shows);
  EXPECT_TRUE(verdicts.empty());
  std::size_t time_over = 0;
  for (const ShowFacts& f : shows) time_over += f.play_mode == model::PlayMode::TimeOver;
  EXPECT_EQ(time_over, 10u);
}

TEST(GameBoundary, LateByMoreThanTheWindowIsANewGame) {
  REQUIRE_SHARED_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::vector<ShowFacts> shows = facts_of(*records);
  std::optional<std::size_t> at_50, back_in_window, back_past_window;
  for (std::size_t i = 0; i < shows.size(); ++i) {
    if (!at_50 && shows[i].cycle == 50) at_50 = i;
    if (!back_in_window && shows[i].cycle == 50 - kReorderWindowCycles) back_in_window = i;
    if (!back_past_window && shows[i].cycle == 50 - kReorderWindowCycles - 1) back_past_window = i;
  }
  ASSERT_TRUE(at_50 && back_in_window && back_past_window);
  GameBoundary b;
  for (std::size_t i = 0; i <= *at_50; ++i) b.on_show(shows[i]);
  EXPECT_EQ(b.on_show(shows[*back_in_window]).kind, GameVerdict::Late);
  EXPECT_EQ(b.on_show(shows[*back_past_window]).kind, GameVerdict::NewGame);
}

TEST(LiveGames, EachGameItsOwnTimelineTheOldestForgottenPastTheBound) {
  REQUIRE_SHARED_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  auto shared = std::make_shared<LiveGames>(1);
  LiveGames& games = *shared;
  auto sink = live_games_sink(shared);
  for (const auto& r : *records) EXPECT_EQ(sink(r.bytes), std::nullopt);
  games.begin_game(GameVerdict{GameVerdict::NewGame, "because", 200});
  for (std::size_t i = 0; i < 100; ++i) sink((*records)[i].bytes);
  ASSERT_EQ(games.count(), 2u);
  testing::expect_same_shows(*games.game(0).timeline, *testing::decode_straight(*records));
  const std::vector<CaptureRecord> first_100(records->begin(), records->begin() + 100);
  testing::expect_same_shows(*games.game(1).timeline, *testing::decode_straight(first_100));
  EXPECT_EQ(games.game(1).began_because, "because");
  EXPECT_EQ(games.newest(), games.game(1).timeline);
  const std::shared_ptr<Timeline> held = games.game(0).timeline;
  games.begin_game(GameVerdict{GameVerdict::NewGame, "again", 80});
  EXPECT_EQ(games.count(), 3u);
  EXPECT_FALSE(games.game(0).timeline);  // forgotten (keep 1 earlier) ...
  EXPECT_EQ(held->size(), 299u);         // ... but alive where it is held
  EXPECT_TRUE(games.game(1).timeline);
  EXPECT_FALSE(games.game(7).timeline);
}

// A live game may run for ever (a trainer's session): past live_memory_bound()'s shows its
// timeline spills the oldest to disk, and what it keeps in memory stays near the bound.
TEST(LiveGames, ALongGameKeepsOnlyTheLiveBoundInMemory) {
  REQUIRE_SHARED_CAPTURE(records, "game1_monitor_v5.bin.gz");
  auto shared = std::make_shared<LiveGames>(1);
  auto sink = live_games_sink(shared);
  const std::size_t bound = live_memory_bound().shows;
  while (shared->newest()->size() < bound + 1024)
    for (const auto& r : *records) sink(r.bytes);
  const StorageStats stats = shared->newest()->storage_stats();
  EXPECT_GT(stats.shows_spilled, 0u);
  EXPECT_LE(stats.shows_in_memory, bound + 512);
  EXPECT_EQ(stats.shows_in_memory + stats.shows_spilled, shared->newest()->size());
  EXPECT_EQ(stats.status, "");
  // The oldest show reads back from the spill file as it came.
  const auto straight = testing::decode_straight(*records);
  EXPECT_EQ(shared->newest()->world(0), straight->world(0));
}

TEST(NumberedLogPath, TheNumberGoesBeforeTheExtension) {
  EXPECT_EQ(numbered_log_path("out.rcg.gz", 1), "out.rcg.gz");
  EXPECT_EQ(numbered_log_path("out.rcg.gz", 2), "out-2.rcg.gz");
  EXPECT_EQ(numbered_log_path("logs/out.rcg", 3), "logs/out-3.rcg");
  EXPECT_EQ(numbered_log_path("out.gz", 2), "out-2.gz");
  EXPECT_EQ(numbered_log_path("dir.v2/out", 2), "dir.v2/out-2");
  EXPECT_EQ(numbered_log_path("game.log.gz", 12), "game.log-12.gz");
}

}  // namespace
}  // namespace monitor
