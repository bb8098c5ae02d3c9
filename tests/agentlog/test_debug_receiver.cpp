// The debug-server receiver on a real socket: the loopback peer replays every datagram the
// fixture game's players sent (game5_debugserver.bin.gz) to its port while a monitor capture
// plays on the monitor port, and the store then holds what each player's .dcl file holds.
// Foreign senders and damaged datagrams are counted and change nothing; a taken port is a
// clear error.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "agentlog/debug_receiver.h"
#include "monitor/monitor_client.h"
#include "monitor/timeline.h"
#include "tests/agentlog/agent_fixture.h"
#include "tests/agentlog/dcl_compare.h"
#include "tests/monitor/datagram_peer.h"
#include "tests/monitor/loopback_server.h"

using namespace agentlog;
using namespace agentlog_test;
using monitor::testing::DatagramPeer;

namespace {

const std::vector<std::string>& capture() {
  static const std::vector<std::string> datagrams = debug_server_datagrams();
  return datagrams;
}

#define REQUIRE_CAPTURE()                                                                         \
  if (capture().empty()) GTEST_SKIP() << "game5_debug debug-server capture absent (" << fixture_dir() \
                                      << "/game5_debugserver.bin.gz)"

std::vector<int> sample_cycles() {
  std::vector<int> out;
  for (int c = 0; c < 300; c += 7) out.push_back(c);
  out.push_back(68);  // its 31 stopped steps: the last one kept
  return out;
}

// A receiver on an ephemeral loopback port.
struct Listening {
  std::shared_ptr<LiveDebugStore> store = std::make_shared<LiveDebugStore>();
  std::unique_ptr<DebugReceiver> receiver;
  explicit Listening(DebugReceiverOptions options = {}) {
    options.bind.port = 0;
    receiver = std::make_unique<DebugReceiver>(options, store);
    std::string error;
    EXPECT_TRUE(receiver->start(error)) << error;
  }
  std::size_t send(DatagramPeer& peer, const std::vector<std::string>& datagrams) const {
    return peer.send_all(receiver->local_endpoint(), datagrams, [this] { return receiver->datagrams(); });
  }
  // Waits until the receiver has read `n` in all (the peer's last burst).
  bool wait_for(std::uint64_t n) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (receiver->datagrams() < n)
      if (std::chrono::steady_clock::now() > until) return false;
      else std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return true;
  }
};

TEST(DebugReceiver, HoldsEachPlayersDclNextToALiveMonitor) {
  REQUIRE_CAPTURE();
  const auto monitor_capture = monitor::testing::fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!monitor_capture) GTEST_SKIP() << "monitor capture game4_nocoach_commands_monitor_v5 absent";
  const auto records = monitor::load_capture(*monitor_capture).records;
  monitor::testing::LoopbackServer server(records);
  ASSERT_TRUE(server.start());
  monitor::MonitorClientOptions client_options;
  client_options.server = server.init_endpoint();
  auto timeline = std::make_shared<monitor::Timeline>();
  monitor::MonitorClient client(client_options, monitor::timeline_sink(timeline));
  ASSERT_TRUE(client.start());

  Listening live;
  auto peer = DatagramPeer::open();
  ASSERT_TRUE(peer);
  EXPECT_EQ(live.send(*peer, capture()), capture().size());
  ASSERT_TRUE(live.wait_for(capture().size()));
  ASSERT_TRUE(server.wait_for_sent(records.size(), std::chrono::seconds(30)));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (client.status().datagrams < records.size() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  client.stop();
  EXPECT_GE(client.status().datagrams, records.size());
  EXPECT_GT(timeline->size(), 250u);  // the shows of the 200-cycle game arrived beside the debug stream
  EXPECT_EQ(client.status().ignored, 0u);  // the debug datagrams went to their own port only

  const LiveDebugCounts c = live.store->counts();
  EXPECT_EQ(c.accepted, 9913u - 22u);
  EXPECT_EQ(c.unattributed, 22u);
  EXPECT_EQ(c.rejected + c.foreign + c.late, 0u) << c.first_rejection;
  const DclComparison cmp = compare_with_dcl(*live.store, sample_cycles());
  EXPECT_GE(cmp.compared, 22u * 40u);
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
}

TEST(DebugReceiver, CountsAndIgnoresAForeignSender) {
  REQUIRE_CAPTURE();
  auto foreign = DatagramPeer::open(0x7f000002);  // 127.0.0.2: another host, as far as the port knows
  if (!foreign) GTEST_SKIP() << "cannot bind 127.0.0.2 on this machine";
  Listening live;  // allows 127.0.0.1 only
  const std::vector<std::string> first(capture().begin(), capture().begin() + 300);
  EXPECT_EQ(live.send(*foreign, first), first.size());
  ASSERT_TRUE(live.wait_for(first.size()));
  EXPECT_EQ(live.store->counts().foreign, first.size());
  EXPECT_EQ(live.store->counts().accepted, 0u);
  EXPECT_EQ(live.store->agents(), 0u);

  auto local = DatagramPeer::open();
  ASSERT_TRUE(local);
  EXPECT_EQ(live.send(*local, first), first.size());
  ASSERT_TRUE(live.wait_for(2 * first.size()));
  EXPECT_EQ(live.store->counts().foreign, first.size());
  EXPECT_GT(live.store->counts().accepted, 0u);
  EXPECT_GT(live.store->agents(), 0u);
}

// Damaged copies of real datagrams: cut in half, bytes flipped, noise of the same length, 64 KB of
// noise, and a real message whose text was made 64 KB long (valid: librcsc sets no limit).
struct Damage {
  std::vector<std::string> flipped;       // sent first: they may name any agent and cycle
  std::vector<std::string> interleaved;   // each right before its original, in the stream
  std::size_t must_reject = 0;            // cut, noise, 64 KB noise
  std::size_t huge_valid = 0;
};

Damage damage(const std::vector<std::string>& real) {
  Damage out;
  std::mt19937 random(15);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t i = 0; i < real.size(); ++i) {
    const std::string& d = real[i];
    if (i % 41 != 5) {
      out.interleaved.push_back(d);
      continue;
    }
    std::string flipped = d;
    for (std::size_t k = 0; k < 4; ++k) flipped[random() % flipped.size()] ^= static_cast<char>(1 + byte(random) % 255);
    out.flipped.push_back(flipped);
    std::string noise(d.size(), '\0');
    for (char& c : noise) c = static_cast<char>(byte(random));
    out.interleaved.push_back(d.substr(0, d.size() / 2));
    out.interleaved.push_back(noise);
    out.must_reject += 2;
    if (i % 4 == 1) {
      std::string big(65000, '\0');
      for (char& c : big) c = static_cast<char>(byte(random));
      big[0] = '(';
      out.interleaved.push_back(big);
      ++out.must_reject;
    } else if (const auto m = d.find("(message \""); m != std::string::npos) {
      std::string huge = d;
      huge.insert(m + 10, std::string(64000 - d.size(), 'x'));
      out.interleaved.push_back(huge);
      ++out.huge_valid;
    }
    out.interleaved.push_back(d);
  }
  return out;
}

TEST(DebugReceiver, CountsDamagedDatagramsAndKeepsTheRest) {
  REQUIRE_CAPTURE();
  const Damage bad = damage(capture());
  ASSERT_GT(bad.must_reject, 500u);
  ASSERT_GT(bad.huge_valid, 100u);
  Listening live;
  auto peer = DatagramPeer::open();
  ASSERT_TRUE(peer);
  EXPECT_EQ(live.send(*peer, bad.flipped), bad.flipped.size());
  EXPECT_EQ(live.send(*peer, bad.interleaved), bad.interleaved.size());
  const std::size_t sent = bad.flipped.size() + bad.interleaved.size();
  ASSERT_TRUE(live.wait_for(sent));
  const LiveDebugCounts c = live.store->counts();
  EXPECT_EQ(c.total(), sent);
  EXPECT_GE(c.rejected, bad.must_reject);
  EXPECT_LE(c.rejected, bad.must_reject + bad.flipped.size());
  EXPECT_GE(c.accepted, 9913u - 22u + bad.huge_valid);
  EXPECT_FALSE(c.first_rejection.empty());
  const DclComparison cmp = compare_with_dcl(*live.store, sample_cycles());
  EXPECT_EQ(cmp.mismatches, 0u) << cmp.first;
}

TEST(DebugReceiver, ATakenPortIsAClearError) {
  auto taken = monitor::UdpSocket::bind({monitor::kLoopbackIp, 0});
  ASSERT_TRUE(taken);
  DebugReceiverOptions options;
  options.bind = taken->local_endpoint();
  DebugReceiver receiver(options, std::make_shared<LiveDebugStore>());
  std::string error;
  EXPECT_FALSE(receiver.start(error));
  const std::string port = std::to_string(options.bind.port);
  EXPECT_NE(error.find("--debug-port " + port), std::string::npos) << error;
  EXPECT_NE(error.find("127.0.0.1:" + port), std::string::npos) << error;
  EXPECT_NE(error.find("--debug-port 0"), std::string::npos) << error;
  EXPECT_NE(error.find("in use"), std::string::npos) << error;
}

TEST(DebugReceiver, StoppedItGivesThePortBack) {
  DebugReceiverOptions options;
  options.bind.port = 0;
  DebugReceiver receiver(options, std::make_shared<LiveDebugStore>());
  std::string error;
  ASSERT_TRUE(receiver.start(error)) << error;
  const monitor::UdpEndpoint bound = receiver.local_endpoint();
  EXPECT_FALSE(monitor::UdpSocket::bind(bound));  // taken while it listens
  receiver.stop();
  EXPECT_TRUE(monitor::UdpSocket::bind(bound));
}

}  // namespace
