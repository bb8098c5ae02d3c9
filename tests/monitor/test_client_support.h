#pragma once
// Shared by the client tests: waiting on a condition, a sink that keeps what it got.
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "monitor/monitor_client.h"

namespace monitor::testing {

inline bool wait_until(const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Keeps every datagram the client accepted, in order (thread-safe).
struct CollectingSink {
  mutable std::mutex mutex;
  std::vector<std::string> datagrams;

  DatagramSink sink() {
    return [this](std::string_view d) -> std::optional<std::string> {
      std::lock_guard lock(mutex);
      datagrams.emplace_back(d);
      return std::nullopt;
    };
  }
  std::vector<std::string> snapshot() const {
    std::lock_guard lock(mutex);
    return datagrams;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex);
    return datagrams.size();
  }
};

inline MonitorClientOptions options_for(const UdpEndpoint& init) {
  MonitorClientOptions o;
  o.server = init;
  // Long: only the silence test shortens it (to 200 ms), so that a loaded machine's
  // pauses do not turn into reconnects in the other tests.
  o.silence_threshold = std::chrono::seconds(10);
  o.retry_initial = std::chrono::milliseconds(50);
  o.retry_max = std::chrono::milliseconds(400);
  return o;
}

}  // namespace monitor::testing
