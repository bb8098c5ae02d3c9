// Loading game1 (the fixtures' full match, 8927 shows, 30.6 MB of text) into a Timeline:
// plain text from memory, gzip from memory, and reading shows back out of the timeline.
// Run: build-logs/tests/benchmarks/monitor_load_benchmark
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "monitor/rcg_reader.h"
#include "tests/support/fixture_files.h"

namespace {

const std::string kGame1 = std::string(FIELDLENS_FIXTURES_DIR) + "/game1_v6.rcg.gz";

const std::string& packed_game1() {
  static const std::string bytes = fieldlens::test::read_file(kGame1);
  return bytes;
}

const std::string& plain_game1() {
  static const std::string text = fieldlens::test::gunzip_file(kGame1);
  return text;
}

void report(benchmark::State& state, const monitor::LoadResult& r, std::size_t text_bytes) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text_bytes));
  state.counters["shows/s"] = benchmark::Counter(static_cast<double>(r.timeline->size()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.counters["timeline_MB"] = static_cast<double>(r.timeline->memory_bytes()) / (1024.0 * 1024.0);
}

void BM_LoadGame1Plain(benchmark::State& state) {
  const std::string& text = plain_game1();
  if (text.empty()) {
    state.SkipWithError("game1_v6.rcg.gz fixture absent");
    return;
  }
  monitor::LoadResult r;
  for (auto _ : state) {
    r = monitor::load_rcg_bytes(text);
    benchmark::DoNotOptimize(r.timeline->size());
  }
  report(state, r, text.size());
}
BENCHMARK(BM_LoadGame1Plain)->Unit(benchmark::kMillisecond)->MinTime(2);

void BM_LoadGame1Gzip(benchmark::State& state) {
  const std::string& packed = packed_game1();
  if (packed.empty()) {
    state.SkipWithError("game1_v6.rcg.gz fixture absent");
    return;
  }
  monitor::LoadResult r;
  for (auto _ : state) {
    r = monitor::load_rcg_bytes(packed);
    benchmark::DoNotOptimize(r.timeline->size());
  }
  report(state, r, plain_game1().size());
}
BENCHMARK(BM_LoadGame1Gzip)->Unit(benchmark::kMillisecond)->MinTime(2);

// zlib alone, for the gzip figure's floor.
void BM_InflateGame1Only(benchmark::State& state) {
  const std::string& packed = packed_game1();
  std::string out(plain_game1().size() + 1, '\0');
  for (auto _ : state) {
    z_stream zs{};
    inflateInit2(&zs, 15 + 16);
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
    zs.avail_in = static_cast<uInt>(packed.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    inflate(&zs, Z_FINISH);
    inflateEnd(&zs);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * plain_game1().size()));
}
BENCHMARK(BM_InflateGame1Only)->Unit(benchmark::kMillisecond)->MinTime(2);

// Expanding one compact show to a WorldState (what the GUI does per frame).
void BM_TimelineWorldAt(benchmark::State& state) {
  static const monitor::LoadResult r = monitor::load_rcg_bytes(plain_game1());
  const std::size_t n = r.timeline->size();
  if (n == 0) {
    state.SkipWithError("game1_v6.rcg.gz fixture absent");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.timeline->world(i));
    i = (i + 7919) % n;
  }
}
BENCHMARK(BM_TimelineWorldAt);

}  // namespace

BENCHMARK_MAIN();
