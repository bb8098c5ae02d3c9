// An endless live session in a minute: 1,000,000 real shows (game1's v5 capture over and
// over, each pass's cycles shifted past the last) into a Timeline with and without the
// live memory bound, through MonitorClient from a loopback peer (UDP) and straight into
// the client's sink, reporting shows/s, memory_bytes(), the spill file and the peak RSS;
// and what a seek to a spilled show costs.
//
// Peak RSS is the process's (VmHWM, reset at the start of each case through
// /proc/self/clear_refs); freed heap is not always returned to the system, so for the RSS
// run each case in its own process (--benchmark_filter), as BENCHMARKS.md does.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/capture_file.h"
#include "monitor/message_decoder.h"
#include "monitor/monitor_client.h"
#include "monitor/timeline.h"
#include "monitor/udp_socket.h"
#include "tests/monitor/loopback_server.h"

namespace {

using namespace monitor;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kShows = 1'000'000;

struct Capture {
  std::vector<std::string> init;   // server_param, player_param, player_type
  std::vector<std::string> shows;  // "(show N ...": every show of the game
  int cycles = 0;                  // the last cycle + 1: the shift from one pass to the next
};

const Capture* game1() {
  static const std::optional<Capture> capture = []() -> std::optional<Capture> {
    const auto path = testing::fixture_path("game1_monitor_v5.bin.gz");
    if (!path) return std::nullopt;
    Capture c;
    for (const CaptureRecord& r : load_capture(*path).records) {
      const std::string_view b = r.bytes;
      if (b.starts_with("(show ")) {
        c.shows.push_back(r.bytes);
        c.cycles = std::max(c.cycles, std::atoi(r.bytes.c_str() + 6) + 1);
      } else if (b.starts_with("(server_param ") || b.starts_with("(player_param ") || b.starts_with("(player_type ")) {
        c.init.push_back(r.bytes);
      }
    }
    return c;
  }();
  return capture ? &*capture : nullptr;
}

// Show k of the endless session: the capture's show k % n, its cycle moved k / n passes on.
std::string show_datagram(const Capture& c, std::size_t k) {
  const std::string& s = c.shows[k % c.shows.size()];
  const std::size_t pass = k / c.shows.size();
  if (pass == 0) return s;
  const std::size_t end = s.find(' ', 6);
  const long cycle = std::atol(s.c_str() + 6) + static_cast<long>(pass) * c.cycles;
  return "(show " + std::to_string(cycle) + s.substr(end);
}

double megabytes(double bytes) { return bytes / (1024.0 * 1024.0); }

std::size_t proc_status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.starts_with(field)) return std::strtoull(line.c_str() + std::strlen(field), nullptr, 10);
  return 0;
}
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

MemoryBound bound_of(const benchmark::State& state) {
  return state.range(0) != 0 ? live_memory_bound() : MemoryBound{};
}

void report(benchmark::State& state, const Timeline& t, std::size_t shows, double seconds, std::size_t rss_start_kb) {
  const StorageStats s = t.storage_stats();
  state.counters["shows_per_s"] = static_cast<double>(shows) / seconds;
  state.counters["memory_MB"] = megabytes(static_cast<double>(t.memory_bytes()));
  state.counters["peak_rss_MB"] = static_cast<double>(proc_status_kb("VmHWM:")) / 1024.0;
  state.counters["rss_at_start_MB"] = static_cast<double>(rss_start_kb) / 1024.0;
  state.counters["spill_file_MB"] = megabytes(static_cast<double>(s.spill_file_bytes));
  state.counters["spilled_shows"] = static_cast<double>(s.shows_spilled);
  if (!s.status.empty()) state.SetLabel(s.status);
}

// The peer: an rcssserver stand-in that answers the dispinit from a dedicated port and
// streams the session, keeping at most `window` shows ahead of what the timeline holds
// (the test's own flow control: a real server's 10 shows/s never outruns the client).
class SessionPeer {
 public:
  SessionPeer(const Capture& capture, std::size_t shows, std::shared_ptr<const Timeline> timeline)
      : capture_(capture), shows_(shows), timeline_(std::move(timeline)) {
    init_ = std::move(*UdpSocket::bind({kLoopbackIp, 0}));
    thread_ = std::thread([this] { run(); });
  }
  ~SessionPeer() {
    stop_ = true;
    thread_.join();
  }
  UdpEndpoint init_endpoint() const { return init_.local_endpoint(); }
  std::size_t sent() const { return sent_.load(); }

 private:
  void run() {
    std::vector<char> buffer(1 << 16);
    std::optional<ReceivedDatagram> hello;
    while (!stop_ && !(hello = init_.receive(buffer.data(), buffer.size(), std::chrono::milliseconds(10)))) {
    }
    if (stop_) return;
    auto dedicated = UdpSocket::bind({kLoopbackIp, 0});
    for (const std::string& d : capture_.init) dedicated->send_to(hello->from, d);
    const std::size_t base = timeline_->size();
    constexpr std::size_t kWindow = 2000;
    for (std::size_t k = 0; k < shows_ && !stop_;) {
      if (k - (timeline_->size() - base) >= kWindow) {
        std::this_thread::sleep_for(std::chrono::microseconds(100));
        continue;
      }
      dedicated->send_to(hello->from, show_datagram(capture_, k));
      sent_.store(++k);
    }
    while (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // keep the port open
  }

  const Capture& capture_;
  std::size_t shows_;
  std::shared_ptr<const Timeline> timeline_;
  UdpSocket init_;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> sent_{0};
  std::thread thread_;
};

// range(0): 1 = live_memory_bound(), 0 = no bound. range(1): shows.
void BM_LiveSessionUdp(benchmark::State& state) {
  const Capture* c = game1();
  if (!c) return state.SkipWithError("fixture game1_monitor_v5 missing");
  const auto shows = static_cast<std::size_t>(state.range(1));
  for (auto _ : state) {
    reset_peak_rss();
    const std::size_t rss_start = proc_status_kb("VmRSS:");
    auto timeline = std::make_shared<Timeline>();
    timeline->set_memory_bound(bound_of(state));
    SessionPeer peer(*c, shows, timeline);
    MonitorClientOptions options;
    options.server = peer.init_endpoint();
    options.silence_threshold = std::chrono::seconds(30);
    MonitorClient client(options, timeline_sink(timeline));
    const auto t0 = Clock::now();
    client.start();
    // Done when every show is in, or when nothing has come for 2 s (datagrams lost).
    std::size_t last = 0;
    auto last_change = Clock::now();
    while (timeline->size() < shows && Clock::now() - last_change < std::chrono::seconds(2)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (timeline->size() != last) {
        last = timeline->size();
        last_change = Clock::now();
      }
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    client.stop();
    report(state, *timeline, timeline->size(), seconds, rss_start);
    state.counters["lost"] = static_cast<double>(shows - std::min(shows, timeline->size()));
    state.counters["rcvbuf_granted_MB"] = megabytes(client.status().receive_buffer_bytes);
  }
}

// The same session handed straight to the client's sink (timeline_sink) on this thread:
// decode + store (+ spill), no sockets.
void BM_LiveSessionSink(benchmark::State& state) {
  const Capture* c = game1();
  if (!c) return state.SkipWithError("fixture game1_monitor_v5 missing");
  const auto shows = static_cast<std::size_t>(state.range(1));
  for (auto _ : state) {
    reset_peak_rss();
    const std::size_t rss_start = proc_status_kb("VmRSS:");
    auto timeline = std::make_shared<Timeline>();
    timeline->set_memory_bound(bound_of(state));
    const DatagramSink sink = timeline_sink(timeline);
    const auto t0 = Clock::now();
    for (const std::string& d : c->init) sink(d);
    for (std::size_t k = 0; k < shows; ++k) sink(show_datagram(*c, k));
    report(state, *timeline, shows, std::chrono::duration<double>(Clock::now() - t0).count(), rss_start);
  }
}

// Seeks in a session of 100,000 shows under the live bound (64,000 of them spilled):
// range(0) 0 = a show still in memory, 1 = a spilled show whose chunk was read a moment
// ago (the cache), 2 = a spilled show in a chunk not read lately (pread + inflate + tables).
void BM_Seek(benchmark::State& state) {
  const Capture* c = game1();
  if (!c) return state.SkipWithError("fixture game1_monitor_v5 missing");
  static const std::shared_ptr<Timeline> t = [c] {
    auto timeline = std::make_shared<Timeline>();
    timeline->set_memory_bound(live_memory_bound());
    for (const std::string& d : c->init) apply_datagram(d, *timeline);
    for (std::size_t k = 0; k < 100'000; ++k) apply_datagram(show_datagram(*c, k), *timeline);
    return timeline;
  }();
  const std::size_t spilled = t->storage_stats().shows_spilled;
  std::mt19937 rng(1);
  std::size_t chunk = 0;
  const std::size_t reads_before = t->storage_stats().chunk_reads;
  for (auto _ : state) {
    std::size_t i = 0;
    switch (state.range(0)) {
      case 0: i = spilled + rng() % (t->size() - spilled); break;
      case 1: i = 256 * 7 + rng() % 256; break;
      default: i = (chunk = (chunk + 37) % (spilled / 256)) * 256 + rng() % 256; break;  // a stride past the cache
    }
    benchmark::DoNotOptimize(t->world(i));
  }
  state.counters["chunk_reads"] = static_cast<double>(t->storage_stats().chunk_reads - reads_before);
  state.counters["spilled_shows"] = static_cast<double>(spilled);
}

BENCHMARK(BM_LiveSessionUdp)
    ->ArgsProduct({{1, 0}, {static_cast<long>(kShows)}})
    ->ArgNames({"bounded", "shows"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_LiveSessionSink)
    ->ArgsProduct({{1, 0}, {static_cast<long>(kShows)}})
    ->ArgNames({"bounded", "shows"})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Seek)->Arg(0)->Arg(1)->Arg(2)->ArgName("kind")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
