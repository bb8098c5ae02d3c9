// Live faults, each on the loopback peer with real capture bytes, each checking what the
// timeline holds afterwards (what was valid kept, nothing twice, in cycle order) and what
// ClientStatus counted. Where each fault of issue #13 is covered:
//   duplicated datagrams ........ DuplicatedPlayOnShowsAreDroppedAndCounted (here)
//   reordered datagrams ......... ReorderedShowsKeepTheCycleOrder (here)
//   a datagram over 8 KB ........ ADatagramOverEightKilobytesIsRejectedAndTheStreamGoesOn (here)
//   a burst of 10,000 shows ..... ClientTransport.BurstOfTenThousandShowsLosesNothing
//   a foreign port .............. ClientTransport.DatagramsFromAnotherPortAreIgnoredAndCounted
//                                 and ...DoNotTakeOverDuringASilence
//   a foreign address ........... DatagramsFromAnotherAddressAreIgnoredAndCounted (here)
//   a compressed stream ......... ClientTransport.CompressedDatagramsAreInflatedAndCommandsCompressedBack,
//                                 TextCapturePlayback/nogame_commands_monitor_v5 and
//                                 .../nogame_compression0_monitor_v5 (timeline = straight decode)
//   an error reply .............. ErrorRepliesAreSurfacedAndLeaveTheTimelineAlone (here),
//                                 ClientTransport.IllegalVersionIsSurfacedAndStopsRetrying
//   silence, then the stream .... ALongSilenceThenTheSameStreamIsOneGame (here, the silence
//                                 scaled down with the thresholds), and
//                                 ClientTransport.SilenceThenRestartReconnectsAndKeepsTheData
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "monitor/capture_file.h"
#include "monitor/game_boundary.h"
#include "monitor/live_games.h"
#include "monitor/message_decoder.h"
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


const char* const kGame4 = "game4_nocoach_commands_monitor_v5.bin.gz";

bool is_play_on_show(const CaptureRecord& r) {
  const auto facts = show_facts(r.bytes);
  return facts && facts->play_mode == model::PlayMode::PlayOn;
}

// A client feeding LiveGames from a loopback peer that plays `records` (and goes silent
// once `pause_at` are out), with the test options changed by `tune`.
struct LivePeer {
  explicit LivePeer(std::vector<CaptureRecord> records, std::size_t pause_at = SIZE_MAX,
                    const std::function<void(MonitorClientOptions&)>& tune = {})
      : server(std::move(records)) {
    server.pause_at(pause_at);
    EXPECT_TRUE(server.start());
    MonitorClientOptions options = testing::options_for(server.init_endpoint());
    if (tune) tune(options);
    client = std::make_unique<MonitorClient>(options, live_games_sink(games), live_games_new_game(games));
    EXPECT_TRUE(client->start());
  }
  // Everything sent has been handled by the client (taken in, dropped or counted).
  bool drained(std::size_t datagrams) {
    return server.wait_for_sent(server.record_count(), 30s) &&
           wait_until([&] { return client->status().datagrams >= datagrams; }, 30s);
  }
  LoopbackServer server;
  std::shared_ptr<LiveGames> games = std::make_shared<LiveGames>();
  std::unique_ptr<MonitorClient> client;
};

void expect_cycles_never_go_back(const Timeline& t) {
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GE(t.key(i).cycle, t.key(i - 1).cycle) << "show " << i;
}

TEST(ClientFaults, DuplicatedPlayOnShowsAreDroppedAndCounted) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  std::vector<CaptureRecord> doubled;
  std::size_t copies = 0;
  for (std::size_t i = 0; i < records->size(); ++i) {
    doubled.push_back((*records)[i]);
    if (i % 9 == 0 && is_play_on_show((*records)[i])) {
      doubled.push_back((*records)[i]);  // the network delivered it twice
      ++copies;
    }
  }
  ASSERT_GE(copies, 10u);
  LivePeer peer(doubled);
  ASSERT_TRUE(peer.drained(doubled.size()));
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.datagrams, doubled.size());
  EXPECT_EQ(st.duplicates, copies);
  EXPECT_EQ(st.late, 0u);
  EXPECT_EQ(st.sink_errors, 0u) << st.last_error;
  EXPECT_EQ(st.games, 1u);
  ASSERT_EQ(peer.games->count(), 1u);
  // Every show once, the server's own time_over repeats included.
  expect_same_shows(*peer.games->newest(), *decode_straight(*records));
}

TEST(ClientFaults, ReorderedShowsKeepTheCycleOrder) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  // Swap some pairs of consecutive play_on shows: the later cycle arrives first.
  std::vector<CaptureRecord> swapped = *records;
  std::vector<CaptureRecord> kept;  // what an append-only timeline can hold: the late one goes
  std::size_t swaps = 0;
  for (std::size_t i = 0; i < records->size(); ++i) {
    const bool swap = i % 11 == 0 && i + 1 < records->size() && is_play_on_show((*records)[i]) &&
                      is_play_on_show((*records)[i + 1]);
    if (swap) {
      std::swap(swapped[i], swapped[i + 1]);
      kept.push_back((*records)[i + 1]);
      ++swaps;
      ++i;
      continue;
    }
    kept.push_back((*records)[i]);
  }
  ASSERT_GE(swaps, 5u);
  LivePeer peer(swapped);
  ASSERT_TRUE(peer.drained(swapped.size()));
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.late, swaps);
  EXPECT_EQ(st.duplicates, 0u);
  EXPECT_EQ(st.games, 1u);
  ASSERT_EQ(peer.games->count(), 1u);
  const Timeline& got = *peer.games->newest();
  expect_cycles_never_go_back(got);
  expect_same_shows(got, *decode_straight(kept));
  EXPECT_EQ(got.size() + swaps, decode_straight(*records)->size());
}

// rcssserver sends at most 8192 bytes a datagram (doc §1). Three real shows in one
// datagram (about 9 KB) are not one message: a sink error, and nothing of it in the
// timeline; the stream goes on.
TEST(ClientFaults, ADatagramOverEightKilobytesIsRejectedAndTheStreamGoesOn) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  std::vector<CaptureRecord> with_big = *records;
  CaptureRecord big;
  for (std::size_t i = 100; big.bytes.size() <= 8192; ++i)
    if ((*records)[i].bytes.starts_with("(show ")) big.bytes += (*records)[i].bytes;
  ASSERT_GT(big.bytes.size(), 8192u);
  with_big.insert(with_big.begin() + 150, big);
  LivePeer peer(with_big);
  ASSERT_TRUE(peer.drained(with_big.size()));
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.datagrams, with_big.size());
  EXPECT_EQ(st.sink_errors, 1u) << st.last_error;
  Timeline scratch;
  const DecodeOutcome outcome = apply_datagram(big.bytes, scratch);
  EXPECT_EQ(outcome.kind, DecodeOutcome::Error);  // the one the sink counted
  EXPECT_EQ(scratch.size(), 0u);
  EXPECT_FALSE(show_facts(big.bytes));  // so it cannot move the game boundary either
  EXPECT_EQ(st.games, 1u);
  expect_same_shows(*peer.games->newest(), *decode_straight(*records));
}

TEST(ClientFaults, DatagramsFromAnotherAddressAreIgnoredAndCounted) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  LivePeer peer(*records, 100);
  ASSERT_TRUE(wait_until([&] { return peer.client->status().datagrams >= 100; }));
  const std::size_t before = peer.client->status().datagrams;
  const std::string real_show = (*records)[120].bytes;
  ASSERT_TRUE(real_show.starts_with("(show "));
  for (int i = 0; i < 3; ++i)
    if (!peer.server.send_from_foreign_address(real_show)) GTEST_SKIP() << "cannot bind 127.0.0.2 here";
  ASSERT_TRUE(wait_until([&] { return peer.client->status().ignored == 3; }));
  EXPECT_EQ(peer.client->status().datagrams, before);
  peer.server.resume();
  ASSERT_TRUE(peer.drained(records->size()));
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.ignored, 3u);
  EXPECT_EQ(st.datagrams, records->size());
  EXPECT_EQ(st.games, 1u);
  expect_same_shows(*peer.games->newest(), *decode_straight(*records));
}

// game4 holds the server's replies to bad commands in msgs ((error illegal_command_form));
// a bare error also comes from the init port mid-game (game3's real bytes). Both reach
// take_replies(); neither is a show, and the connection carries on.
TEST(ClientFaults, ErrorRepliesAreSurfacedAndLeaveTheTimelineAlone) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  REQUIRE_SHARED_CAPTURE(game3, "game3_commands_monitor_v3.bin.gz");
  const auto bare = std::find_if(game3->begin(), game3->end(),
                                 [](const CaptureRecord& r) { return r.bytes.starts_with("(error "); });
  ASSERT_NE(bare, game3->end());
  LivePeer peer(*records, 150);
  ASSERT_TRUE(wait_until([&] { return peer.client->status().datagrams >= 150; }));
  const std::uint16_t port = peer.client->status().dedicated->port;
  peer.server.send_from_init_port(bare->bytes);
  std::vector<ServerReply> replies;
  ASSERT_TRUE(wait_until([&] {
    for (auto& r : peer.client->take_replies()) replies.push_back(r);
    return std::any_of(replies.begin(), replies.end(), [](auto& r) { return r.bare(); });
  }));
  peer.server.resume();
  ASSERT_TRUE(peer.drained(records->size()));
  for (auto& r : peer.client->take_replies()) replies.push_back(r);
  EXPECT_TRUE(std::any_of(replies.begin(), replies.end(), [](auto& r) {
    return !r.bare() && r.kind == ServerReply::Kind::Error && r.text == "(error illegal_command_form)";
  }));
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.state, ConnectionState::Connected);
  EXPECT_EQ(st.dedicated->port, port);
  EXPECT_EQ(st.connects, 1u);
  EXPECT_EQ(st.sink_errors, 0u) << st.last_error;
  EXPECT_EQ(st.games, 1u);
  expect_same_shows(*peer.games->newest(), *decode_straight(*records));
}

// A silence many times the threshold (issue #13: 30 s against rcssserver's 2 s; here
// 100 ms and 8 re-sent dispinits with the back-off capped at 200 ms), then the same server
// carries on from the same port: one game, every show once, one connect.
TEST(ClientFaults, ALongSilenceThenTheSameStreamIsOneGame) {
  REQUIRE_SHARED_CAPTURE(records, kGame4);
  LivePeer peer(*records, 150, [](MonitorClientOptions& o) {
    o.silence_threshold = 100ms;
    o.retry_initial = 20ms;
    o.retry_max = 200ms;
  });
  ASSERT_TRUE(wait_until([&] { return peer.client->status().datagrams >= 150; }));
  const auto dispinits = [](const std::vector<testing::ReceivedCommand>& got) {
    return std::count_if(got.begin(), got.end(),
                         [](auto& c) { return c.on_init_port && c.text.starts_with("(dispinit "); });
  };
  // The first dispinit, then 8 more while the server is silent.
  ASSERT_TRUE(peer.server.wait_for_received([&](auto& got) { return dispinits(got) >= 9; }, 20s));
  EXPECT_EQ(peer.client->status().state, ConnectionState::Waiting);
  peer.server.resume();
  ASSERT_TRUE(peer.drained(records->size()));
  ASSERT_TRUE(wait_until([&] { return peer.client->status().state == ConnectionState::Connected; }));
  std::size_t bare_errors = 0;
  for (const auto& r : peer.client->take_replies()) bare_errors += r.bare();
  EXPECT_GE(bare_errors, 8u);  // each re-sent dispinit: the server still knows this monitor
  const ClientStatus st = peer.client->status();
  EXPECT_EQ(st.connects, 1u);
  EXPECT_EQ(st.games, 1u);
  EXPECT_EQ(st.duplicates + st.late, 0u);
  EXPECT_EQ(peer.games->count(), 1u);
  expect_same_shows(*peer.games->newest(), *decode_straight(*records));
}

}  // namespace
}  // namespace monitor
