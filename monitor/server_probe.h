#pragma once
// The window's offer to connect: is a server listening on the init port (protocol code, so
// here in monitor/, beside the client).
#include <chrono>
#include <cstdint>
#include <optional>

#include "monitor/udp_socket.h"

namespace monitor {

// Non-blocking check for a server on the init port, by the handshake every real capture
// starts with: sends (dispinit version 5); the server answers from a new (dedicated) port with
// server_param, and poll() then says (dispbye) there so the server forgets the probe, and
// reports true. Nothing answering within `give_up_ms` means no offer (and no output).
// Costs one socket and one datagram at launch; nothing blocks.
class ServerProbe {
 public:
  explicit ServerProbe(std::uint16_t port = 6000);
  // True once a reply came; gives up (false for good) after `give_up_ms`.
  bool poll(int give_up_ms = 1500);
  bool done() const { return done_; }

 private:
  std::optional<UdpSocket> socket_;
  std::chrono::steady_clock::time_point start_;
  bool answered_ = false;
  bool done_ = false;
};

}  // namespace monitor
