// The window's live session with a debug port (--debug-port): beside the monitor connection it
// listens for the agents' debug-server messages and exposes them to the Agent panel as a
// DebugViewSource; a port that cannot open is an error shown once, and the session goes on.
#include <gtest/gtest.h>

#include <string>

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "app/gui/game_session.h"
#include "tests/monitor/datagram_peer.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

namespace fieldlens::gui {
namespace {

using namespace std::chrono_literals;

std::string game5(const std::string& file) { return std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug/" + file; }

// The fixture's debug-server capture, records as sent by the 22 players.
std::vector<std::string> debug_datagrams() {
  const monitor::CaptureLoad load = monitor::load_capture(game5("game5_debugserver.bin.gz"));
  std::vector<std::string> out;
  for (const auto& r : load.records) out.push_back(r.bytes);
  return out;
}

std::unique_ptr<monitor::testing::LoopbackServer> monitor_server() {
  const auto path = monitor::testing::fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!path) return nullptr;
  auto server = std::make_unique<monitor::testing::LoopbackServer>(monitor::load_capture(*path).records);
  if (!server->start()) return nullptr;
  return server;
}

TEST(GameSessionDebugPort, TheLiveAgentsMessagesReachTheDebugViews) {
  const std::vector<std::string> datagrams = debug_datagrams();
  auto server = monitor_server();
  if (datagrams.empty() || !server) GTEST_SKIP() << "game5_debug capture or game4 monitor capture absent";
  GameSession session;
  session.set_debug_port(monitor::UdpEndpoint{monitor::kLoopbackIp, 0});
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server->init_endpoint().port), error)) << error;
  const auto port = session.debug_endpoint();
  ASSERT_TRUE(port);
  ASSERT_NE(session.debug_views(), nullptr);
  auto peer = monitor::testing::DatagramPeer::open();
  ASSERT_TRUE(peer);
  const auto store = session.debug_store();
  EXPECT_EQ(peer->send_all(*port, datagrams, [&] { return store->counts().total(); }), datagrams.size());
  ASSERT_TRUE(monitor::testing::wait_until([&] { return store->counts().total() >= datagrams.size(); }));
  EXPECT_FALSE(session.take_error());

  // Right 10 at cycle 50 (agent-debug.md 3.5): as its .dcl file has it, turned to the server's frame.
  const auto dcl = agentlog::DclFile::open(game5("HeliosR-10.dcl.gz"));
  ASSERT_EQ(dcl.cycle_records(50).size(), 1u);
  agentlog::DebugView expected = dcl.decode(dcl.cycle_records(50)[0]);
  agentlog::to_server_frame(expected, model::Side::Right);
  const auto view = session.debug_views()->view(model::Side::Right, 10, 50);
  ASSERT_TRUE(view && view->self);
  EXPECT_EQ(view->self->pos, expected.self->pos);
  EXPECT_DOUBLE_EQ(view->self->pos.x(), -2.23);
  EXPECT_EQ(view->message, expected.message);
  EXPECT_NE(session.debug_status_line().find(": 22 agents, 9891 messages"), std::string::npos)
      << session.debug_status_line();

  // Disconnected, the port closes and what came stays readable; another source drops it.
  session.disconnect();
  EXPECT_FALSE(session.debug_endpoint());
  ASSERT_NE(session.debug_views(), nullptr);
  EXPECT_TRUE(session.debug_views()->view(model::Side::Right, 10, 50));
  session.open_sample();
  EXPECT_EQ(session.debug_views(), nullptr);
}

TEST(GameSessionDebugPort, ATakenPortIsAnErrorAndTheSessionGoesOn) {
  auto server = monitor_server();
  if (!server) GTEST_SKIP() << "game4 monitor capture absent";
  auto taken = monitor::UdpSocket::bind({monitor::kLoopbackIp, 0});
  ASSERT_TRUE(taken);
  GameSession session;
  session.set_debug_port(taken->local_endpoint());
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server->init_endpoint().port), error)) << error;
  EXPECT_TRUE(session.connected());
  EXPECT_EQ(session.debug_views(), nullptr);
  const auto shown = session.take_error();
  ASSERT_TRUE(shown);
  EXPECT_NE(shown->find("--debug-port " + std::to_string(taken->local_endpoint().port)), std::string::npos) << *shown;
  EXPECT_NE(shown->find("goes on without"), std::string::npos) << *shown;
  EXPECT_TRUE(monitor::testing::wait_until([&] { return session.timeline().size() > 100; }, 20s));
}

TEST(GameSessionDebugPort, NoDebugPortUnlessAsked) {
  auto server = monitor_server();
  if (!server) GTEST_SKIP() << "game4 monitor capture absent";
  GameSession session;
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server->init_endpoint().port), error)) << error;
  EXPECT_EQ(session.debug_views(), nullptr);
  EXPECT_FALSE(session.debug_endpoint());
  EXPECT_EQ(session.debug_status_line(), "");
}

}  // namespace
}  // namespace fieldlens::gui
