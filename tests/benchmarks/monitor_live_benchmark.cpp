// The live monitor path: a real capture through the loopback peer into MonitorClient,
// with a counting sink (transport only) and with the timeline sink (transport + decode),
// a 5,000-show back-to-back burst, and zlib inflation of one compressed datagram.
#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "tests/support/capture_file.h"
#include "monitor/message_decoder.h"
#include "monitor/monitor_client.h"
#include "monitor/timeline.h"
#include "tests/monitor/loopback_server.h"

namespace {

using namespace monitor;

const std::vector<CaptureRecord>* capture(const std::string& name) {
  static std::map<std::string, std::vector<CaptureRecord>> cache;
  if (auto it = cache.find(name); it != cache.end()) return &it->second;
  const auto path = testing::fixture_path(name);
  if (!path) return nullptr;
  return &(cache[name] = load_capture(*path).records);
}

MonitorClientOptions options_for(const UdpEndpoint& init) {
  MonitorClientOptions o;
  o.server = init;
  o.silence_threshold = std::chrono::seconds(30);
  return o;
}

bool wait_for(const std::function<bool()>& done, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

// One full playback per iteration; reports datagrams/s and the datagrams lost.
void play(benchmark::State& state, const std::vector<CaptureRecord>& records, bool decode,
          int receive_buffer_bytes = 32 << 20) {
  std::uint64_t lost = 0, datagrams = 0;
  int granted = 0;
  for (auto _ : state) {
    auto timeline = std::make_shared<Timeline>();
    std::atomic<std::size_t> counted{0};
    DatagramSink sink = decode ? timeline_sink(timeline)
                               : DatagramSink([&](std::string_view) -> std::optional<std::string> {
                                   counted.fetch_add(1, std::memory_order_relaxed);
                                   return std::nullopt;
                                 });
    testing::LoopbackServer server(records);
    server.start();
    auto options = options_for(server.init_endpoint());
    options.receive_buffer_bytes = receive_buffer_bytes;
    MonitorClient client(options, sink);
    client.start();
    server.wait_for_sent(records.size(), std::chrono::seconds(60));
    wait_for([&] { return client.status().datagrams >= records.size(); }, std::chrono::seconds(3));
    const auto st = client.status();
    granted = st.receive_buffer_bytes;
    datagrams += records.size();
    lost += records.size() - std::min<std::uint64_t>(st.datagrams, records.size());
    client.stop();
  }
  state.counters["datagrams_per_s"] =
      benchmark::Counter(static_cast<double>(datagrams), benchmark::Counter::kIsRate);
  state.counters["lost"] = static_cast<double>(lost);
  state.counters["rcvbuf_granted"] = granted;
}

void BM_Game1Transport(benchmark::State& state) {
  const auto* r = capture("game1_monitor_v5.bin.gz");
  if (!r) return state.SkipWithError("fixture game1_monitor_v5 missing");
  play(state, *r, false);
}
void BM_Game1TransportAndDecode(benchmark::State& state) {
  const auto* r = capture("game1_monitor_v5.bin.gz");
  if (!r) return state.SkipWithError("fixture game1_monitor_v5 missing");
  play(state, *r, true);
}
void BM_Burst5000Shows(benchmark::State& state) {
  const auto* r = capture("game1_monitor_v5.bin.gz");
  if (!r) return state.SkipWithError("fixture game1_monitor_v5 missing");
  std::vector<CaptureRecord> burst;
  for (const auto& rec : *r)
    if (rec.bytes.starts_with("(show ") && burst.size() < 5000) burst.push_back(rec);
  // range(0): receive buffer asked for, in MiB (4 = what a non-root process gets with
  // the default net.core.rmem_max here; the kernel doubles it).
  play(state, burst, false, static_cast<int>(state.range(0)) << 20);
}
// The decode alone, for comparison: apply_datagram over the same records.
void BM_Game1DecodeOnly(benchmark::State& state) {
  const auto* r = capture("game1_monitor_v5.bin.gz");
  if (!r) return state.SkipWithError("fixture game1_monitor_v5 missing");
  for (auto _ : state) {
    Timeline timeline;
    for (const auto& rec : *r) apply_datagram(rec.bytes, timeline);
    benchmark::DoNotOptimize(timeline.size());
  }
  state.counters["datagrams_per_s"] = benchmark::Counter(
      static_cast<double>(r->size() * state.iterations()), benchmark::Counter::kIsRate);
}
void BM_InflateShow(benchmark::State& state) {
  const auto* r = capture("nogame_commands_monitor_v5.bin.gz");
  if (!r) return state.SkipWithError("fixture nogame_commands_monitor_v5 missing");
  const std::string& packed = r->back().bytes;
  for (auto _ : state) benchmark::DoNotOptimize(inflate_datagram(packed));
}

BENCHMARK(BM_Game1Transport)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Game1TransportAndDecode)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Burst5000Shows)->Arg(32)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_Game1DecodeOnly)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_InflateShow)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
