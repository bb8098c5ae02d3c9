// Two games on one port: the loopback peer plays capture A, goes silent, then acts as a
// NEW server (new dedicated port, a fresh dispinit expected) playing capture B. The client
// announces the new game before B's server_param, so LiveGames holds two timelines, each
// equal to its own capture decoded straight.
#include <gtest/gtest.h>

#include <map>

#include "monitor/capture_file.h"
#include "monitor/game_boundary.h"
#include "monitor/live_games.h"
#include "monitor/monitor_client.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

namespace monitor {
namespace {

using namespace std::chrono_literals;
using testing::decode_straight;
using testing::expect_same_shows;
using testing::fixture_path;
using testing::LoopbackServer;
using testing::wait_until;

// The records of `all` up to and including the first show of `cycle`.
std::vector<CaptureRecord> through_cycle(const std::vector<CaptureRecord>& all, int cycle) {
  std::vector<CaptureRecord> out;
  for (const auto& r : all) {
    out.push_back(r);
    if (const auto facts = show_facts(r.bytes); facts && facts->cycle == cycle) break;
  }
  return out;
}

struct TwoGames {
  std::shared_ptr<LiveGames> games = std::make_shared<LiveGames>();
  ClientStatus status;
  std::vector<GameVerdict> announced;
};

// A to its end, a silence past the client's threshold, then B from a new server.
TwoGames play_two_games(const std::vector<CaptureRecord>& a, const std::vector<CaptureRecord>& b) {
  TwoGames run;
  LoopbackServer server(a);
  EXPECT_TRUE(server.start());
  auto options = testing::options_for(server.init_endpoint());
  options.silence_threshold = 200ms;
  std::mutex mutex;
  auto new_game = [&, begin = live_games_new_game(run.games)](const GameVerdict& v) {
    {
      std::lock_guard lock(mutex);
      run.announced.push_back(v);
    }
    begin(v);
  };
  MonitorClient client(options, live_games_sink(run.games), new_game);
  EXPECT_TRUE(client.start());
  EXPECT_TRUE(server.wait_for_sent(a.size(), 30s));
  EXPECT_TRUE(wait_until([&] { return client.status().datagrams >= a.size(); }, 30s));
  const std::uint16_t first_port = server.dedicated_port();
  server.restart_with(b);  // silent from now until the client's dispinit meets the new server
  EXPECT_TRUE(wait_until([&] { return server.records_sent() == b.size(); }, 30s));
  EXPECT_TRUE(wait_until([&] { return client.status().datagrams >= a.size() + b.size(); }, 30s));
  EXPECT_NE(server.dedicated_port(), first_port);
  client.stop();
  run.status = client.status();
  std::lock_guard lock(mutex);
  return run;
}

TEST(ClientGames, ARestartedServerOnThePortIsASecondGame) {
  const auto* game1 = testing::shared_capture("game1_monitor_v5.bin.gz");
  const auto* game4 = testing::shared_capture("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!game1 || !game4) GTEST_SKIP() << "fixtures game1_monitor_v5 / game4_nocoach_commands_monitor_v5 absent";
  // Issue #13: stopped at cycle 97, then another match on the same port.
  const std::vector<CaptureRecord> a = through_cycle(*game1, 97);
  const TwoGames run = play_two_games(a, *game4);
  EXPECT_EQ(run.status.connects, 2u);
  EXPECT_EQ(run.status.games, 2u);
  EXPECT_EQ(run.status.sink_errors, 0u) << run.status.last_error;
  ASSERT_EQ(run.announced.size(), 1u);
  EXPECT_EQ(run.announced[0].previous_cycle, 97);
  EXPECT_NE(run.announced[0].reason.find("handshake"), std::string::npos) << run.announced[0].reason;
  ASSERT_EQ(run.games->count(), 2u);
  expect_same_shows(*run.games->game(0).timeline, *decode_straight(a));
  expect_same_shows(*run.games->game(1).timeline, *decode_straight(*game4));
  EXPECT_EQ(run.games->game(1).began_because, run.announced[0].reason);
  // B's params went to B, not over A's.
  EXPECT_EQ(run.games->game(0).timeline->params().player_types.size(), 18u);
  EXPECT_EQ(run.games->game(1).timeline->params().player_types.size(), 18u);
}

// The same capture twice (a server restarted for a replay of the same match).
TEST(ClientGames, TheSameCaptureTwiceIsTwoGames) {
  const auto* game4 = testing::shared_capture("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!game4) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 absent";
  const TwoGames run = play_two_games(*game4, *game4);
  EXPECT_EQ(run.status.games, 2u);
  ASSERT_EQ(run.games->count(), 2u);
  const auto want = decode_straight(*game4);
  expect_same_shows(*run.games->game(0).timeline, *want);
  expect_same_shows(*run.games->game(1).timeline, *want);
}

}  // namespace
}  // namespace monitor
