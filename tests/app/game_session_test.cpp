#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/gui/game_session.h"
#include "monitor/game_boundary.h"
#include "monitor/server_probe.h"
#include "tests/support/capture_file.h"
#include "monitor/rcg_reader.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"
#include "test_support.h"

namespace fieldlens::gui {
namespace {

TEST(GameSession, RecordingWritesTheShownTimelineAsALogThatReadsBack) {
  GameSession session;
  session.open_sample();
  ASSERT_GT(session.source().size(), 200u);
  const auto path = temp_path("record.rcg.gz");
  std::string error;
  ASSERT_TRUE(session.start_recording(path.string(), error)) << error;
  EXPECT_TRUE(session.recording());
  session.sync_recording();
  session.stop_recording();
  EXPECT_FALSE(session.recording());
  const monitor::LoadResult back = monitor::load_rcg_file(path.string());
  EXPECT_FALSE(back.error) << back.error->message;
  EXPECT_EQ(back.timeline->size(), session.source().size());
  EXPECT_EQ(back.timeline->world(100), session.source().world(100));
  std::filesystem::remove(path);
}

TEST(GameSession, ABadRecordingPathOrLogIsAnErrorNotACrash) {
  GameSession session;
  session.open_sample();
  std::string error;
  EXPECT_FALSE(session.start_recording("/nonexistent-dir/x.rcg", error));
  EXPECT_NE(error.find("/nonexistent-dir/x.rcg"), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(session.open_log("/nonexistent-dir/game.rcg", error));
  EXPECT_NE(error.find("/nonexistent-dir/game.rcg"), std::string::npos) << error;
  EXPECT_GT(session.source().size(), 0u);  // still the sample
}

TEST(GameSession, AnEmptyFileOrADirectoryIsRefusedBeforeAnyThreadStarts) {
  GameSession session;
  session.open_sample();
  const auto empty = temp_path("empty.rcg");
  { std::ofstream touch(empty); }
  std::string error;
  EXPECT_FALSE(session.open_log(empty.string(), error));
  EXPECT_NE(error.find("is empty"), std::string::npos) << error;
  error.clear();
  const auto dir = temp_path("dir.rcg");
  std::filesystem::create_directory(dir);
  EXPECT_FALSE(session.open_log(dir.string(), error));
  EXPECT_NE(error.find(dir.string()), std::string::npos) << error;
  EXPECT_FALSE(session.loading());
  EXPECT_GT(session.source().size(), 0u);  // still the sample
  std::filesystem::remove(empty);
  std::filesystem::remove(dir);
}

TEST(GameSession, ALogLoadsInTheBackground) {
  const auto path = std::filesystem::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "fixture absent: " << path;
  GameSession session;
  std::string error;
  const std::size_t shows = monitor::load_rcg_file(path.string()).timeline->size();
  // The window wakes its loop with this; it comes once per log, after loading() turned false.
  std::atomic<int> loaded_calls{0};
  std::atomic<bool> loading_when_called{false};
  session.on_loaded([&] {
    loading_when_called = loading_when_called || session.loading();
    ++loaded_calls;
  });
  // As the window opens its log at launch (one parse thread) and later (one per core).
  int opened = 0;
  for (const unsigned threads : {1u, 0u}) {
    ASSERT_TRUE(session.open_log(path.string(), error, threads)) << error;
    ++opened;
    while (loaded_calls < opened) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_FALSE(session.loading());
    EXPECT_FALSE(session.take_error());
    EXPECT_EQ(session.source().size(), shows) << threads << " threads";
  }
  EXPECT_EQ(loaded_calls, 2);
  EXPECT_FALSE(loading_when_called);
}

// `fieldlens --connect --monitor-version 2`: the session asks for the binary v2 protocol
// and its timeline fills with game1's v2 capture (shows, params, player types).
TEST(GameSession, ConnectsWithTheMonitorVersionAskedFor) {
  const auto path = monitor::testing::fixture_path("game1_monitor_v2_first300.bin.gz");
  if (!path) GTEST_SKIP() << "fixture game1_monitor_v2_first300.bin.gz absent under FIELDLENS_FIXTURES_DIR";
  monitor::CaptureLoad capture = monitor::load_capture(*path);
  ASSERT_FALSE(capture.error) << *capture.error;
  monitor::testing::LoopbackServer server(std::move(capture.records));
  ASSERT_TRUE(server.start());
  GameSession session;
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server.init_endpoint().port), error, 2)) << error;
  EXPECT_TRUE(session.live());
  monitor::testing::wait_until([&] { return session.timeline().size() >= 410; }, std::chrono::seconds(20));
  EXPECT_EQ(session.timeline().size(), 410u);
  EXPECT_EQ(session.timeline().params().player_types.size(), 18u);
  const auto received = server.received();
  ASSERT_FALSE(received.empty());
  EXPECT_EQ(received[0].text, std::string("(dispinit version 2)\0", 21));
  session.disconnect();
}

// Issue #13 in the window: the peer plays game1 to cycle 97, goes silent, then comes back
// as a new server playing game4. The live view moves on to a new timeline; the first game
// is listed, can be shown as a log and left again for the live one; a recording of the
// live game goes on in NAME-2.
TEST(GameSession, ANewGameOnThePortIsANewTimelineAndTheEarlierOneStaysReachable) {
  const auto p1 = monitor::testing::fixture_path("game1_monitor_v5.bin.gz");
  const auto p4 = monitor::testing::fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!p1 || !p4) GTEST_SKIP() << "fixtures game1_monitor_v5 / game4_nocoach_commands_monitor_v5 absent";
  std::vector<monitor::CaptureRecord> first;
  for (monitor::CaptureRecord& r : monitor::load_capture(*p1).records) {
    const auto facts = monitor::show_facts(r.bytes);
    if (facts && facts->cycle > 97) break;
    first.push_back(std::move(r));
  }
  const std::vector<monitor::CaptureRecord> second = monitor::load_capture(*p4).records;
  const auto want_first = monitor::testing::decode_straight(first);
  const auto want_second = monitor::testing::decode_straight(second);
  using monitor::testing::expect_same_shows;
  using monitor::testing::wait_until;

  monitor::testing::LoopbackServer server(first);
  ASSERT_TRUE(server.start());
  GameSession session;
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server.init_endpoint().port), error, 5,
                              std::chrono::milliseconds(200)))
      << error;
  ASSERT_TRUE(wait_until([&] { return session.timeline().size() == want_first->size(); }));
  const auto recording = temp_path("live.rcg.gz");
  ASSERT_TRUE(session.start_recording(recording.string(), error)) << error;
  ASSERT_TRUE(server.wait_for_sent(first.size(), std::chrono::seconds(10)));
  server.restart_with(second);

  // The window's loop: take in a new game, keep the recording in sync.
  bool moved_on = false;
  ASSERT_TRUE(wait_until([&] {
    moved_on = session.follow_new_game() || moved_on;
    session.sync_recording();
    return moved_on && session.timeline().size() == want_second->size();
  }));
  EXPECT_TRUE(session.live());
  expect_same_shows(session.timeline(), *want_second);
  const std::vector<std::string> earlier = session.earlier_games();
  ASSERT_EQ(earlier.size(), 1u);
  EXPECT_EQ(earlier[0], "HeliosNorth 0 - 0 HeliosSouth, cycles 0..97 (" + std::to_string(want_first->size()) +
                            " shows)");
  EXPECT_FALSE(session.shown_earlier_game());

  // File > Recent games > the first one: shown as a log while the live game goes on.
  EXPECT_FALSE(session.show_earlier_game(1));
  ASSERT_TRUE(session.show_earlier_game(0));
  EXPECT_FALSE(session.live());
  EXPECT_TRUE(session.connected());
  EXPECT_EQ(session.shown_earlier_game(), 0u);
  expect_same_shows(session.timeline(), *want_first);
  EXPECT_NE(session.label().find("earlier game"), std::string::npos) << session.label();
  EXPECT_NE(session.status_line().find("earlier game"), std::string::npos) << session.status_line();
  EXPECT_FALSE(session.follow_new_game());  // nothing new
  session.back_to_live();
  EXPECT_TRUE(session.live());
  expect_same_shows(session.timeline(), *want_second);

  session.stop_recording();
  const monitor::LoadResult log1 = monitor::load_rcg_file(recording.string());
  ASSERT_FALSE(log1.error) << log1.error->message;
  expect_same_shows(*log1.timeline, *want_first);
  const auto recording2 = temp_path("live-2.rcg.gz");
  const monitor::LoadResult log2 = monitor::load_rcg_file(recording2.string());
  ASSERT_FALSE(log2.error) << log2.error->message;
  expect_same_shows(*log2.timeline, *want_second);
  std::filesystem::remove(recording);
  std::filesystem::remove(recording2);

  // The game that was live joins the list when the connection closes.
  session.disconnect();
  EXPECT_FALSE(session.connected());
  ASSERT_EQ(session.earlier_games().size(), 2u);
  EXPECT_EQ(session.earlier_games()[1], "NoCoachL 0 - 0 NoCoachR, cycles 0..200 (" +
                                            std::to_string(want_second->size()) + " shows)");
}

// Team names are the server's bytes; the menu shows them to ImGui, which needs UTF-8.
// game4 with one byte of the left team's name made invalid (0xff) in every show.
TEST(GameSession, EarlierGameLabelsAreValidUtf8WhateverTheServerSent) {
  const auto p4 = monitor::testing::fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!p4) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 absent";
  std::vector<monitor::CaptureRecord> records = monitor::load_capture(*p4).records;
  std::size_t changed = 0;
  for (monitor::CaptureRecord& r : records) {
    const std::size_t at = r.bytes.find("(tm NoCoachL ");
    if (at == std::string::npos) continue;
    r.bytes[at + 4 + 7] = '\xff';  // "NoCoach\xff"
    ++changed;
  }
  ASSERT_GT(changed, 200u);
  monitor::testing::LoopbackServer server(records);
  ASSERT_TRUE(server.start());
  GameSession session;
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server.init_endpoint().port), error)) << error;
  ASSERT_TRUE(monitor::testing::wait_until([&] { return session.timeline().size() == 299u; }));
  session.disconnect();
  ASSERT_EQ(session.earlier_games().size(), 1u);
  EXPECT_EQ(session.earlier_games()[0], "NoCoach\uFFFD 0 - 0 NoCoachR, cycles 0..200 (299 shows)");
}

using monitor::ServerProbe;

// Polls like the window's loop does (every few ms) until the probe gives its answer.
bool poll_until_done(ServerProbe& probe, int give_up_ms) {
  while (!probe.done()) {
    probe.poll(give_up_ms);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return probe.poll(give_up_ms);
}

TEST(ServerProbe, AServerOnTheInitPortIsFoundByTheRecordedHandshakeAndToldGoodbye) {
  const auto path = monitor::testing::fixture_path("nogame_mixed_monitor_v5.bin.gz");
  if (!path) GTEST_SKIP() << "fixture nogame_mixed_monitor_v5.bin.gz absent under FIELDLENS_FIXTURES_DIR";
  monitor::CaptureLoad capture = monitor::load_capture(*path);
  ASSERT_FALSE(capture.error) << *capture.error;
  monitor::testing::LoopbackServer server(std::move(capture.records));
  ASSERT_TRUE(server.start());
  ServerProbe probe(server.init_endpoint().port);
  EXPECT_FALSE(probe.done());  // nothing waited for in the constructor
  EXPECT_TRUE(poll_until_done(probe, 10000));
  // The peer saw a real monitor's dispinit on the init port, then the goodbye on the port it
  // answered from, so a real server drops the probe instead of streaming shows to it.
  ASSERT_TRUE(server.wait_for_received([](const auto& r) { return r.size() >= 2; }, std::chrono::seconds(10)));
  const auto received = server.received();
  EXPECT_TRUE(received[0].on_init_port);
  EXPECT_EQ(received[0].text, std::string("(dispinit version 5)\0", 21));
  EXPECT_FALSE(received[1].on_init_port);
  EXPECT_EQ(received[1].text, std::string("(dispbye)\0", 10));
}

TEST(ServerProbe, NoServerMeansNoOfferAndNoOutput) {
  std::uint16_t free_port = 0;
  {
    auto socket = monitor::UdpSocket::bind(monitor::UdpEndpoint{monitor::kLoopbackIp, 0});
    ASSERT_TRUE(socket);
    free_port = socket->local_endpoint().port;
  }  // closed: nothing listens there now
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  ServerProbe probe(free_port);
  EXPECT_FALSE(probe.done());
  EXPECT_FALSE(probe.poll(100));
  EXPECT_FALSE(poll_until_done(probe, 100));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace fieldlens::gui
