#include "tests/monitor/datagram_peer.h"

#include <thread>

namespace monitor::testing {
namespace {
// A burst stays far below the smallest default receive buffer (~208 KB).
constexpr std::size_t kBurstDatagrams = 32;
constexpr std::size_t kBurstBytes = 96 * 1024;
}  // namespace

std::optional<DatagramPeer> DatagramPeer::open(std::uint32_t ip, std::string* error) {
  auto socket = UdpSocket::bind(UdpEndpoint{ip, 0}, error);
  if (!socket) return std::nullopt;
  return DatagramPeer(std::move(*socket));
}

std::size_t DatagramPeer::send_all(const UdpEndpoint& to, const std::vector<std::string>& datagrams,
                                   const std::function<std::uint64_t()>& taken_in, std::chrono::milliseconds stall) {
  const std::uint64_t base = taken_in();
  std::size_t sent = 0, burst = 0, burst_bytes = 0;
  for (const std::string& d : datagrams) {
    if (burst == kBurstDatagrams || burst_bytes + d.size() > kBurstBytes) {
      const auto until = std::chrono::steady_clock::now() + stall;
      while (taken_in() < base + sent) {
        if (std::chrono::steady_clock::now() > until) return sent;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      burst = burst_bytes = 0;
    }
    if (!socket_.send_to(to, d)) return sent;
    ++sent;
    ++burst;
    burst_bytes += d.size();
  }
  return sent;
}

}  // namespace monitor::testing
