// The live client's transport: handshake and ports, wrong-port datagrams, silence and
// reconnect, bursts, compression and the init port's bare errors. The server side is the
// loopback peer replaying real captures; only the refusal tests use a bare socket.
#include <gtest/gtest.h>

#include <algorithm>

#include "monitor/live_games.h"
#include "tests/support/capture_file.h"
#include "monitor/monitor_client.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

namespace monitor {
namespace {

using namespace std::chrono_literals;
using testing::CollectingSink;
using testing::fixture_path;
using testing::LoopbackServer;
using testing::ReceivedCommand;
using testing::wait_until;

const std::string kDispinit("(dispinit version 5)\0", 21);
const std::string kDispbye("(dispbye)\0", 10);

std::optional<std::vector<CaptureRecord>> capture_records(const std::string& name) {
  const auto path = fixture_path(name);
  if (!path) return std::nullopt;
  CaptureLoad load = load_capture(*path);
  if (load.error) return std::nullopt;
  return std::move(load.records);
}

#define REQUIRE_CAPTURE(var, name)                                                        \
  auto var = capture_records(name);                                                          \
  if (!var) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR"

// Index and start of the first datagram that differs (or a length mismatch), for
// failure messages that fit on a screen.
std::optional<std::string> first_difference(const std::vector<std::string>& got,
                                            const std::vector<std::string>& want) {
  for (std::size_t i = 0; i < std::min(got.size(), want.size()); ++i)
    if (got[i] != want[i])
      return "datagram " + std::to_string(i) + ": got '" + got[i].substr(0, 60) + "' want '" +
             want[i].substr(0, 60) + "'";
  if (got.size() != want.size())
    return "got " + std::to_string(got.size()) + " datagrams, want " + std::to_string(want.size());
  return std::nullopt;
}

// The dispinits the server got on its init port: one, or more when a slow server answered
// after the client's first re-send (50 ms back-off in these tests).
std::size_t dispinits_received(const std::vector<ReceivedCommand>& got) {
  return static_cast<std::size_t>(std::count_if(got.begin(), got.end(), [](auto& c) {
    return c.on_init_port && c.text == kDispinit;
  }));
}

TEST(ClientTransport, HandshakeCommandsToTheDedicatedPortAndByeOnStop) {
  REQUIRE_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::size_t total = records->size();
  LoopbackServer server(std::move(*records));
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  MonitorClient client(testing::options_for(server.init_endpoint()), sink.sink());
  ASSERT_TRUE(client.start());

  ASSERT_TRUE(wait_until([&] { return client.status().datagrams == total; }));
  const ClientStatus st = client.status();
  EXPECT_EQ(st.state, ConnectionState::Connected);
  ASSERT_TRUE(st.dedicated);
  EXPECT_EQ(st.dedicated->port, server.dedicated_port());
  EXPECT_NE(st.dedicated->port, server.init_endpoint().port);
  EXPECT_EQ(st.connects, 1u);
  EXPECT_EQ(st.ignored, 0u);
  EXPECT_TRUE(st.handshake_rtt_ms);
  EXPECT_GT(st.receive_buffer_bytes, 0);

  ASSERT_TRUE(client.send(format_dispstart()));
  ASSERT_TRUE(client.send(*format_move_player(model::Side::Left, 1, 10, 10, 45)));
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) { return got.size() >= dispinits_received(got) + 2; }, 5s));
  client.stop();
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) { return got.size() >= dispinits_received(got) + 3; }, 5s));

  const auto got = server.received();
  const std::size_t k = dispinits_received(got);  // all before the commands
  ASSERT_GE(k, 1u);
  ASSERT_EQ(got.size(), k + 3);
  for (std::size_t i = 0; i < k; ++i) {
    EXPECT_EQ(got[i].text, kDispinit);  // with its NUL, on the init port
    EXPECT_TRUE(got[i].on_init_port);
  }
  EXPECT_EQ(got[k].text, std::string("(dispstart)\0", 12));
  EXPECT_FALSE(got[k].on_init_port);
  EXPECT_EQ(got[k + 1].text, std::string("(dispplayer 1 1 160 160 45)\0", 28));
  EXPECT_FALSE(got[k + 1].on_init_port);
  EXPECT_EQ(got[k + 2].text, kDispbye);
  EXPECT_FALSE(got[k + 2].on_init_port);
  for (const auto& c : got) EXPECT_EQ(c.from, got[0].from);  // one socket throughout
  EXPECT_EQ(client.status().state, ConnectionState::Disconnected);
  EXPECT_FALSE(client.send(format_dispstart()));  // stopped: refused, not queued
}

TEST(ClientTransport, DatagramsFromAnotherPortAreIgnoredAndCounted) {
  REQUIRE_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::size_t total = records->size();
  const std::string real_show = (*records)[21].bytes;  // a show still to come (25 is a msg)
  LoopbackServer server(std::move(*records));
  server.pause_at(20);
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  MonitorClient client(testing::options_for(server.init_endpoint()), sink.sink());
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(wait_until([&] { return client.status().datagrams == 20; }));

  for (int i = 0; i < 3; ++i) server.send_from_stray_port(real_show);
  ASSERT_TRUE(wait_until([&] { return client.status().ignored == 3; }));
  server.resume();
  ASSERT_TRUE(wait_until([&] { return client.status().datagrams == total; }));
  EXPECT_EQ(client.status().ignored, 3u);
  EXPECT_EQ(sink.size(), total);  // the stray copies never reached the sink
}

// While the server is silent the client waits for a reply to its re-sent dispinit, but a
// show from another port of the server's host is no reply: only a handshake (server_param
// first) may move the connection. The same server then carries on: one game, every show.
TEST(ClientTransport, DatagramsFromAnotherPortDoNotTakeOverDuringASilence) {
  REQUIRE_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::vector<CaptureRecord> all = *records;
  LoopbackServer server(std::move(*records));
  server.pause_at(150);
  ASSERT_TRUE(server.start());
  auto games = std::make_shared<LiveGames>();
  auto options = testing::options_for(server.init_endpoint());
  options.silence_threshold = 200ms;
  MonitorClient client(options, live_games_sink(games), live_games_new_game(games));
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(wait_until([&] { return client.status().state == ConnectionState::Waiting; }));
  const std::uint16_t port = client.status().dedicated->port;
  for (int i = 0; i < 3; ++i) server.send_from_stray_port(all[160].bytes);  // a real show
  ASSERT_TRUE(wait_until([&] { return client.status().ignored == 3; }));
  server.resume();
  ASSERT_TRUE(wait_until([&] { return client.status().datagrams == all.size(); }));
  const ClientStatus st = client.status();
  EXPECT_EQ(st.dedicated->port, port);
  EXPECT_EQ(st.connects, 1u);
  EXPECT_EQ(st.games, 1u);
  EXPECT_EQ(games->count(), 1u);
  testing::expect_same_shows(*games->newest(), *testing::decode_straight(all));
}

TEST(ClientTransport, SilenceThenRestartReconnectsAndKeepsTheData) {
  REQUIRE_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  const std::vector<CaptureRecord> all = *records;
  LoopbackServer server(std::move(*records));
  server.pause_at(150);
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  auto options = testing::options_for(server.init_endpoint());
  options.silence_threshold = 200ms;
  MonitorClient client(options, sink.sink());
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(wait_until([&] { return sink.size() == 150; }));
  const std::uint16_t first_port = client.status().dedicated->port;

  // Silence past the 200 ms threshold: Waiting, and a dispinit goes to the init port.
  ASSERT_TRUE(wait_until([&] { return client.status().state == ConnectionState::Waiting; }));
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) {
        return std::count_if(got.begin(), got.end(),
                             [](auto& c) { return c.on_init_port && c.text == kDispinit; }) >= 2;
      },
      5s));
  // This server still knows the client, so the re-sent dispinit gets the bare error,
  // which the client surfaces.
  std::vector<ServerReply> replies;
  ASSERT_TRUE(wait_until([&] {
    for (auto& r : client.take_replies()) replies.push_back(r);
    return !replies.empty();
  }));
  EXPECT_EQ(replies[0].text, "(error only_init_allowed_on_init_port)");
  EXPECT_TRUE(replies[0].bare());
  EXPECT_EQ(replies[0].kind, ServerReply::Kind::Error);

  // The server restarts: the next dispinit opens a new dedicated port.
  server.restart();
  ASSERT_TRUE(wait_until([&] { return server.records_sent() == all.size(); }));
  ASSERT_TRUE(wait_until([&] {
    const auto st = client.status();
    return st.state == ConnectionState::Connected && st.connects == 2 &&
           st.dedicated->port != first_port;
  }));
  // Everything before and after the gap reached the sink, in order; the restarted
  // server sent its 20 init datagrams again.
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < 150; ++i) expected.push_back(all[i].bytes);
  for (std::size_t i = 0; i < 20; ++i) expected.push_back(all[i].bytes);
  for (std::size_t i = 150; i < all.size(); ++i) expected.push_back(all[i].bytes);
  // (The init port's bare errors are surfaced as replies, not handed to the sink.)
  ASSERT_TRUE(wait_until([&] { return sink.size() >= expected.size(); }));
  const std::vector<std::string> got = sink.snapshot();
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_EQ(first_difference(got, expected), std::nullopt);
  EXPECT_EQ(server.dedicated_port(), client.status().dedicated->port);
}

// rcssmonitor without --auto-reconnect: once the server is silent the client gives up. No
// dispinit is re-sent, and what the server sends after that no longer reaches the sink.
TEST(ClientTransport, WithoutReconnectASilenceDisconnectsForGood) {
  REQUIRE_CAPTURE(records, "game4_nocoach_commands_monitor_v5.bin.gz");
  LoopbackServer server(std::move(*records));
  server.pause_at(150);
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  auto options = testing::options_for(server.init_endpoint());
  options.silence_threshold = 200ms;
  options.reconnect = false;
  MonitorClient client(options, sink.sink());
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(wait_until([&] { return sink.size() == 150; }));
  ASSERT_TRUE(wait_until([&] { return client.status().state == ConnectionState::Disconnected; }));
  EXPECT_NE(client.status().last_error.find("auto-reconnect is off"), std::string::npos);

  server.resume();
  ASSERT_TRUE(wait_until([&] { return server.records_sent() == server.record_count(); }));
  ASSERT_TRUE(wait_until([&] { return client.status().ignored > 0; }));
  EXPECT_EQ(sink.size(), 150u);
  EXPECT_EQ(client.status().state, ConnectionState::Disconnected);
  const auto dispinits = [&] {
    const auto got = server.received();
    return std::count_if(got.begin(), got.end(), [](auto& c) { return c.on_init_port && c.text == kDispinit; });
  };
  EXPECT_EQ(dispinits(), 1);
}

// 10,000 shows back to back: all of game1's 9316, then game2's first 684 (a new game: the
// cycle goes back from 8000 to 0). Every one reaches the sink in order, and the two games'
// timelines equal their shows decoded straight.
TEST(ClientTransport, BurstOfTenThousandShowsLosesNothing) {
  REQUIRE_CAPTURE(game1, "game1_monitor_v5.bin.gz");
  REQUIRE_CAPTURE(game2, "game2_monitor_v4.bin.gz");
  constexpr std::size_t kBurst = 10000;
  std::vector<CaptureRecord> first, second;
  for (auto& r : *game1)
    if (r.bytes.starts_with("(show ")) first.push_back(r);
  for (auto& r : *game2)
    if (r.bytes.starts_with("(show ") && first.size() + second.size() < kBurst) second.push_back(r);
  std::vector<CaptureRecord> burst = first;
  burst.insert(burst.end(), second.begin(), second.end());
  ASSERT_EQ(burst.size(), kBurst);
  LoopbackServer server(burst);  // speed 0: back to back
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  auto games = std::make_shared<LiveGames>();
  auto to_both = [&, apply = live_games_sink(games), collect = sink.sink()](std::string_view d) {
    collect(d);
    return apply(d);
  };
  auto options = testing::options_for(server.init_endpoint());
  MonitorClient client(options, to_both, live_games_new_game(games));
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(server.wait_for_sent(kBurst, 30s));
  // Generous: the datagrams are already in the socket buffer or the client's queue.
  wait_until([&] { return sink.size() == kBurst; }, 30s);
  const auto got = sink.snapshot();
  ASSERT_EQ(got.size(), kBurst) << "granted receive buffer " << client.status().receive_buffer_bytes;
  std::vector<std::string> want;
  for (auto& r : burst) want.push_back(r.bytes);
  EXPECT_EQ(first_difference(got, want), std::nullopt);
  const ClientStatus st = client.status();
  EXPECT_EQ(st.datagrams, kBurst);
  EXPECT_EQ(st.sink_errors, 0u) << st.last_error;
  EXPECT_EQ(st.games, 2u);
  ASSERT_EQ(games->count(), 2u);
  testing::expect_same_shows(*games->game(0).timeline, *testing::decode_straight(first));
  testing::expect_same_shows(*games->game(1).timeline, *testing::decode_straight(second));
}

TEST(ClientTransport, CompressedDatagramsAreInflatedAndCommandsCompressedBack) {
  REQUIRE_CAPTURE(records, "nogame_commands_monitor_v5.bin.gz");
  const std::vector<CaptureRecord> all = *records;
  LoopbackServer server(std::move(*records));
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  MonitorClient client(testing::options_for(server.init_endpoint()), sink.sink());
  ASSERT_TRUE(client.start());
  // (status() is published after the sink got a turn's datagrams, with their replies.)
  ASSERT_TRUE(wait_until([&] { return client.status().datagrams == all.size(); }));
  EXPECT_EQ(client.status().sink_errors, 0u);
  EXPECT_TRUE(client.status().compression);

  const auto got = sink.snapshot();
  std::size_t inflated = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].tok == "?") {
      ++inflated;
      EXPECT_TRUE(got[i].starts_with("(show ")) << i;
      EXPECT_EQ(got[i].back(), '\0');
    } else {
      EXPECT_EQ(got[i], all[i].bytes) << i;
    }
  }
  EXPECT_EQ(inflated, 11u);

  // Every reply in the capture was surfaced: 7 msg-wrapped and the bare one, plus the
  // init port's bare error for each re-sent dispinit (none unless the server was slow).
  std::vector<ServerReply> replies;
  std::size_t extra_errors = 0;
  ASSERT_TRUE(wait_until([&] {
    for (auto& r : client.take_replies()) replies.push_back(r);
    extra_errors = dispinits_received(server.received()) - 1;
    return replies.size() >= 8 + extra_errors;
  }));
  ASSERT_EQ(replies.size(), 8u + extra_errors);
  EXPECT_EQ(std::count_if(replies.begin(), replies.end(), [](auto& r) { return r.bare(); }),
            static_cast<std::ptrdiff_t>(1 + extra_errors));
  const auto last_wrapped =
      std::find_if(replies.rbegin(), replies.rend(), [](auto& r) { return !r.bare(); });
  ASSERT_NE(last_wrapped, replies.rend());
  EXPECT_EQ(last_wrapped->text, "(ok compression 3)");

  // After (ok compression 3) the server only understands compressed commands.
  ASSERT_TRUE(client.send(format_dispstart()));
  client.stop();
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) { return got.size() >= dispinits_received(got) + 2; }, 5s));
  const auto sent = server.received();
  const std::size_t k = dispinits_received(sent);
  for (std::size_t i = 0; i < k; ++i) EXPECT_FALSE(sent[i].compressed);
  EXPECT_EQ(sent[k].text, std::string("(dispstart)\0", 12));
  EXPECT_TRUE(sent[k].compressed);
  EXPECT_EQ(sent[k + 1].text, kDispbye);
  EXPECT_TRUE(sent[k + 1].compressed);
}

// A pause while compression is on: the re-sent dispinit goes to the init port as plain
// text, and once the same server carries on, commands are still compressed.
TEST(ClientTransport, CompressionSurvivesAPauseOfTheSameServer) {
  REQUIRE_CAPTURE(records, "nogame_commands_monitor_v5.bin.gz");
  const std::size_t total = records->size();
  LoopbackServer server(std::move(*records));
  server.pause_at(total - 3);  // inside the compressed tail
  ASSERT_TRUE(server.start());
  CollectingSink sink;
  auto options = testing::options_for(server.init_endpoint());
  options.silence_threshold = 200ms;
  MonitorClient client(options, sink.sink());
  ASSERT_TRUE(client.start());
  ASSERT_TRUE(wait_until([&] { return sink.size() == total - 3; }));
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) {
        return std::count_if(got.begin(), got.end(), [](auto& c) {
                 return c.on_init_port && c.text == kDispinit && !c.compressed;
               }) >= 2;
      },
      5s));
  server.resume();
  ASSERT_TRUE(wait_until([&] { return sink.size() == total; }));
  ASSERT_TRUE(client.send(format_dispstart()));
  ASSERT_TRUE(server.wait_for_received(
      [](auto& got) { return !got.empty() && !got.back().on_init_port; }, 5s));
  const auto last = server.received().back();
  EXPECT_EQ(last.text, std::string("(dispstart)\0", 12));
  EXPECT_TRUE(last.compressed);
}

TEST(ClientTransport, ZlibHelpersRoundTrip) {
  const std::string text("(dispstart)\0", 12);
  const std::string packed = deflate_datagram(text, 3);
  EXPECT_TRUE(looks_like_zlib(packed));
  EXPECT_FALSE(looks_like_zlib(text));
  EXPECT_FALSE(looks_like_zlib("{\"show\":1}"));
  EXPECT_EQ(inflate_datagram(packed), text);
  EXPECT_FALSE(inflate_datagram(packed.substr(0, 2)));
  std::string garbage = packed;
  garbage[3] = static_cast<char>(garbage[3] ^ 0x55);
  garbage[4] = static_cast<char>(garbage[4] ^ 0x55);
  const auto bad = inflate_datagram(garbage);
  EXPECT_TRUE(!bad || *bad != text);
}

// A bare socket playing the init port of a server that refuses the version.
TEST(ClientTransport, IllegalVersionIsSurfacedAndStopsRetrying) {
  auto fake = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(fake);
  auto options = testing::options_for(fake->local_endpoint());
  options.version = 7;
  MonitorClient client(options, {});
  ASSERT_TRUE(client.start());
  char buffer[256];
  const auto d = fake->receive(buffer, sizeof buffer, 5000ms);
  ASSERT_TRUE(d);
  EXPECT_EQ(std::string(buffer, d->size), std::string("(dispinit version 7)\0", 21));
  fake->send_to(d->from, std::string("(error illegal_client_version)\0", 31));
  std::vector<ServerReply> replies;
  ASSERT_TRUE(wait_until([&] {
    for (auto& r : client.take_replies()) replies.push_back(r);
    return !replies.empty();
  }));
  EXPECT_EQ(replies[0].text, "(error illegal_client_version)");
  EXPECT_TRUE(replies[0].bare());
  const auto st = client.status();
  EXPECT_EQ(st.state, ConnectionState::Disconnected);
  EXPECT_NE(st.last_error.find("illegal_client_version"), std::string::npos);
  EXPECT_FALSE(st.dedicated);
}

// A slow server: the client re-sends its dispinit before the first reply, and the bare
// error answering the second dispinit arrives before the dedicated port's first datagram.
// The client still adopts that port, and the error is a reply, not a stream datagram.
TEST(ClientTransport, RetriedDispinitWhoseErrorOvertakesTheReplyStillConnects) {
  auto init = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  auto dedicated = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(init && dedicated);
  CollectingSink sink;
  MonitorClient client(testing::options_for(init->local_endpoint()), sink.sink());
  ASSERT_TRUE(client.start());
  char buffer[256];
  std::optional<ReceivedDatagram> d;
  for (int i = 0; i < 2; ++i) {  // the first dispinit and its retry (50 ms later)
    d = init->receive(buffer, sizeof buffer, 5000ms);
    ASSERT_TRUE(d) << "dispinit " << i;
    EXPECT_EQ(std::string(buffer, d->size), kDispinit);
  }
  init->send_to(d->from, std::string("(error only_init_allowed_on_init_port)\0", 39));
  const std::string show("(show 0 ((b) 0 0 0 0))\0", 23);
  dedicated->send_to(d->from, show);
  ASSERT_TRUE(wait_until([&] {  // the show was handled, adopted or ignored
    const auto st = client.status();
    return st.datagrams + st.ignored >= 1;
  }));
  const auto st = client.status();
  EXPECT_EQ(st.state, ConnectionState::Connected);
  ASSERT_TRUE(st.dedicated);
  EXPECT_EQ(st.dedicated->port, dedicated->local_endpoint().port);
  EXPECT_EQ(st.datagrams, 1u);
  EXPECT_EQ(st.ignored, 0u);
  EXPECT_EQ(sink.snapshot(), std::vector<std::string>{show});
  const auto replies = client.take_replies();
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].text, "(error only_init_allowed_on_init_port)");
}

TEST(ClientTransport, NoServerKeepsRetryingTheInitPort) {
  auto fake = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  ASSERT_TRUE(fake);
  MonitorClient client(testing::options_for(fake->local_endpoint()), {});
  ASSERT_TRUE(client.start());
  char buffer[256];
  for (int i = 0; i < 3; ++i) {
    const auto d = fake->receive(buffer, sizeof buffer, 5000ms);
    ASSERT_TRUE(d) << "dispinit " << i;
    EXPECT_EQ(std::string(buffer, d->size), kDispinit);
  }
  EXPECT_EQ(client.status().state, ConnectionState::Connecting);
  EXPECT_EQ(client.status().datagrams, 0u);
}

}  // namespace
}  // namespace monitor
