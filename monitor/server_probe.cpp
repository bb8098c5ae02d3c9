#include "monitor/server_probe.h"

#include <string_view>

namespace monitor {

ServerProbe::ServerProbe(std::uint16_t port) : start_(std::chrono::steady_clock::now()) {
  socket_ = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  if (!socket_ || !socket_->send_to(UdpEndpoint{kLoopbackIp, port},
                                    std::string_view("(dispinit version 5)\0", 21))) {
    done_ = true;
  }
}

bool ServerProbe::poll(int give_up_ms) {
  if (done_) return answered_;
  char buffer[8192];
  if (const auto reply = socket_->receive(buffer, sizeof buffer, std::chrono::milliseconds(0))) {
    socket_->send_to(reply->from, std::string_view("(dispbye)\0", 10));
    answered_ = true;
    done_ = true;
  } else if (std::chrono::steady_clock::now() - start_ > std::chrono::milliseconds(give_up_ms)) {
    done_ = true;
  }
  return answered_;
}

}  // namespace monitor
