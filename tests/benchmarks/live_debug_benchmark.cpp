// The live debug store (agentlog/live_debug_store.h) on the fixture's debug-server capture: how
// fast the network thread takes datagrams in, what a kept cycle costs in memory, and how fast
// the UI reads one agent's view of a cycle. "Full game": the capture's 300 cycles repeated 20
// times with the cycles shifted by 301 each time (6020 cycles, 198,260 datagrams).
// Run: build/tests/benchmarks/agentlog_benchmark --benchmark_filter=Live
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <charconv>
#include <random>
#include <string>
#include <vector>

#include "agentlog/live_debug_store.h"

namespace {

const std::string kCapture = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug/game5_debugserver.bin.gz";

std::vector<std::string> capture() {
  std::string raw;
  gzFile f = gzopen(kCapture.c_str(), "rb");
  char buf[1 << 16];
  int n = 0;
  while (f != nullptr && (n = gzread(f, buf, sizeof(buf))) > 0) raw.append(buf, static_cast<std::size_t>(n));
  if (f != nullptr) gzclose(f);
  std::vector<std::string> out;
  for (std::size_t at = 0; at + 4 <= raw.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    if (at + 4 + len > raw.size()) break;
    out.emplace_back(raw.data() + at + 4, len);
    at += 4 + len;
  }
  return out;
}

// The datagram with its "(time C," moved on by `shift` cycles.
std::string shifted(const std::string& d, int shift) {
  const std::size_t at = d.find("(time ");
  if (at == std::string::npos || shift == 0) return d;
  const std::size_t from = at + 6;
  int cycle = 0;
  const auto [end, ec] = std::from_chars(d.data() + from, d.data() + d.size(), cycle);
  if (ec != std::errc()) return d;
  return d.substr(0, from) + std::to_string(cycle + shift) + d.substr(static_cast<std::size_t>(end - d.data()));
}

const std::vector<std::string>& full_game() {
  static const std::vector<std::string> game = [] {
    const std::vector<std::string> one = capture();
    std::vector<std::string> all;
    for (int k = 0; k < 20; ++k)
      for (const std::string& d : one) all.push_back(shifted(d, k * 301));
    return all;
  }();
  return game;
}

void BM_LiveStoreTakesAFullGame(benchmark::State& state) {
  const auto& game = full_game();
  if (game.empty()) return state.SkipWithError("game5_debugserver.bin.gz absent");
  std::size_t bytes = 0;
  for (const std::string& d : game) bytes += d.size();
  for (auto _ : state) {
    agentlog::LiveDebugStore store;
    for (const std::string& d : game) store.add(d);
    state.PauseTiming();
    state.counters["cycles_kept"] = static_cast<double>(store.cycles_kept());
    state.counters["store_MB"] = static_cast<double>(store.memory_bytes()) / 1e6;
    state.counters["bytes_per_agent_cycle"] =
        static_cast<double>(store.memory_bytes()) / static_cast<double>(store.cycles_kept());
    state.ResumeTiming();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * game.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_LiveStoreTakesAFullGame)->Unit(benchmark::kMillisecond)->Iterations(2);

// The UI asking one agent's view of a random cycle of the full game: mostly a compressed chunk
// (inflated once, then kept for the next cycles), in the server's frame.
void BM_LiveStoreViewOfACycle(benchmark::State& state) {
  const auto& game = full_game();
  if (game.empty()) return state.SkipWithError("game5_debugserver.bin.gz absent");
  agentlog::LiveDebugStore store;
  for (const std::string& d : game) store.add(d);
  std::mt19937 random(1);
  std::uniform_int_distribution<int> cycle(1, 6019);
  const bool sequential = state.range(0) == 1;
  int c = 1;
  for (auto _ : state) {
    c = sequential ? (c % 6019) + 1 : cycle(random);
    benchmark::DoNotOptimize(store.view(model::Side::Right, 10, c));
  }
}
BENCHMARK(BM_LiveStoreViewOfACycle)->Arg(0)->Arg(1)->ArgName("sequential")->Unit(benchmark::kMicrosecond);

}  // namespace
