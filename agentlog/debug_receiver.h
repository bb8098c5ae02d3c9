#pragma once
// The debug server end of --debug_server_connect: a UDP socket on its own thread (no GL) that
// reads every datagram agents send (no handshake, one message a decision), drops those from
// senders that are not allowed (counted), and hands the rest to a LiveDebugStore, which parses
// them as untrusted input (bad bytes are counted, never a crash).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "agentlog/live_debug_store.h"
#include "monitor/udp_socket.h"

namespace agentlog {

inline constexpr std::uint16_t kDebugServerPort = 6032;  // librcsc's debug_server_port (6000 + 32)

struct DebugReceiverOptions {
  monitor::UdpEndpoint bind{monitor::kLoopbackIp, kDebugServerPort};
  // Sender addresses whose datagrams are read; any other is counted foreign and dropped.
  std::vector<std::uint32_t> allowed{monitor::kLoopbackIp};
  int receive_buffer_bytes = 4 << 20;  // asked for: 330 datagrams a second come in bursts
};

// Called on the network thread with each datagram from an allowed sender, as received (for
// `record`, which saves them): before the store reads it.
using DebugDatagramTap = std::function<void(std::string_view datagram)>;

class DebugReceiver {
 public:
  DebugReceiver(DebugReceiverOptions options, std::shared_ptr<LiveDebugStore> store, DebugDatagramTap tap = {});
  ~DebugReceiver();  // stop()
  DebugReceiver(const DebugReceiver&) = delete;
  DebugReceiver& operator=(const DebugReceiver&) = delete;

  // Binds and starts the thread; false with `error` saying which port and option when it
  // cannot (the port taken by another debug server, say). Starting twice does nothing.
  bool start(std::string& error);
  void stop();  // idempotent; what was queued on the socket until then is still read

  monitor::UdpEndpoint local_endpoint() const { return local_; }  // the port bound (0 before)
  int receive_buffer_bytes() const { return receive_buffer_; }     // what the kernel granted
  // Every one read, foreign included, once the store has counted it.
  std::uint64_t datagrams() const { return datagrams_.load(); }
  const std::shared_ptr<LiveDebugStore>& store() const { return store_; }

 private:
  void run();
  void take(const monitor::UdpEndpoint& from, std::string_view datagram);
  DebugReceiverOptions options_;
  std::shared_ptr<LiveDebugStore> store_;
  DebugDatagramTap tap_;
  monitor::UdpSocket socket_;
  monitor::UdpEndpoint local_;
  int receive_buffer_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> datagrams_{0};
  std::thread thread_;
};

// "--debug-port 6032: cannot listen on 127.0.0.1:6032: Address already in use (...)": what
// start() reports, naming the option and the way to turn the port off.
std::string debug_port_error(const monitor::UdpEndpoint& bind, const std::string& socket_error);

}  // namespace agentlog
