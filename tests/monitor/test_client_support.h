#pragma once
// Shared by the client tests: waiting on a condition, a sink that keeps what it got, the
// reference timeline of a capture and the comparison with it.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "monitor/capture_file.h"
#include "monitor/message_decoder.h"
#include "monitor/monitor_client.h"
#include "monitor/timeline.h"
#include "tests/monitor/loopback_server.h"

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

// A real capture from the fixtures, read once per test process; nullptr when absent.
inline const std::vector<CaptureRecord>* shared_capture(const std::string& name) {
  static std::map<std::string, std::vector<CaptureRecord>> cache;
  if (const auto it = cache.find(name); it != cache.end()) return &it->second;
  const auto path = fixture_path(name);
  if (!path) return nullptr;
  CaptureLoad load = load_capture(*path);
  if (load.error) return nullptr;
  return &(cache[name] = std::move(load.records));
}

#define REQUIRE_SHARED_CAPTURE(var, name)                                   \
  const std::vector<CaptureRecord>* var = ::monitor::testing::shared_capture(name); \
  if (!var) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR"

// The reference: apply_datagram over the records (zlib ones inflated first), as if no
// network had been in between.
inline std::shared_ptr<Timeline> decode_straight(const std::vector<CaptureRecord>& records) {
  auto timeline = std::make_shared<Timeline>();
  for (const auto& r : records) {
    if (looks_like_zlib(r.bytes)) {
      if (const auto text = inflate_datagram(r.bytes)) apply_datagram(*text, *timeline);
    } else {
      apply_datagram(r.bytes, *timeline);
    }
  }
  return timeline;
}

// Same shows (cycle, sub-step and every value) in the same order, and the same params.
inline void expect_same_shows(const Timeline& got, const Timeline& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got.key(i), want.key(i)) << "show " << i;
    ASSERT_EQ(got.world(i), want.world(i)) << "show " << i << " cycle " << want.key(i).cycle;
  }
  EXPECT_TRUE(got.params() == want.params());
}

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
