#pragma once
// A sender with no handshake, as librcsc agents talk to a debug server: its own UDP socket on
// a loopback address (127.0.0.1, or another of 127/8 to play a foreign host) sends recorded
// datagrams to one endpoint. Paced by the receiver, not by time: after each burst it waits until
// `taken_in()` (the receiver's count of datagrams read) has caught up, so none is lost to a full
// socket buffer and the result never depends on how fast the machine is.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "monitor/udp_socket.h"

namespace monitor::testing {

class DatagramPeer {
 public:
  // Nothing (and error) when the address cannot be bound.
  static std::optional<DatagramPeer> open(std::uint32_t ip = kLoopbackIp, std::string* error = nullptr);

  // Sends every datagram in order; returns how many went out before the end or a stall (the
  // receiver did not catch up within `stall`).
  std::size_t send_all(const UdpEndpoint& to, const std::vector<std::string>& datagrams,
                       const std::function<std::uint64_t()>& taken_in,
                       std::chrono::milliseconds stall = std::chrono::seconds(10));

 private:
  explicit DatagramPeer(UdpSocket socket) : socket_(std::move(socket)) {}
  UdpSocket socket_;
};

}  // namespace monitor::testing
