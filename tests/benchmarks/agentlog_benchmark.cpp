// The debug logs of a full game for all 22 players at once (about 1.5 GB): built here by
// repeating each game5_debug player's log 20 times with shifted cycles (0..6019) into a temp
// dir, removed at exit. Measures: opening and indexing all 22 (a thread per core; target
// <= 2 s on 2 cores, resident memory <= 150 MB), one player's messages and shapes of a cycle
// (<= 2 ms), and a text search over all 22 (<= 1 s). Files are in the page cache (just written).
// Also: the fixture's 22 .log.gz opened as they are (inflate + index).
// Run: build/tests/benchmarks/agentlog_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "agentlog/agent_files.h"
#include "agentlog/log_search.h"

namespace {

namespace fs = std::filesystem;

const std::string kFixture = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";
constexpr int kRepeats = 20;     // 301 cycles each: a 6000-cycle game
constexpr int kCycleShift = 301;

std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while (f != nullptr && (n = gzread(f, buf, sizeof(buf))) > 0) text.append(buf, static_cast<std::size_t>(n));
  if (f != nullptr) gzclose(f);
  return text;
}

// One player's full-game log: the fixture's lines with their cycle shifted by k * 301.
void write_full_game(const std::string& source, const fs::path& target) {
  const std::string text = gunzip(source);
  std::FILE* out = std::fopen(target.c_str(), "wb");
  if (out == nullptr) return;
  std::string buffer;
  buffer.reserve(9u << 20);
  for (int k = 0; k < kRepeats; ++k) {
    for (std::size_t at = 0; at < text.size();) {
      std::size_t nl = text.find('\n', at);
      if (nl == std::string::npos) nl = text.size();
      int cycle = 0;
      const auto [p, ec] = std::from_chars(text.data() + at, text.data() + nl, cycle);
      char digits[16];
      const auto [q, ec2] = std::to_chars(digits, digits + sizeof(digits), cycle + k * kCycleShift);
      (void)ec2;
      if (ec == std::errc()) buffer.append(digits, q);
      buffer.append(ec == std::errc() ? p : text.data() + at, text.data() + nl);
      buffer += '\n';
      at = nl + 1;
      if (buffer.size() > (8u << 20)) {
        std::fwrite(buffer.data(), 1, buffer.size(), out);
        buffer.clear();
      }
    }
  }
  std::fwrite(buffer.data(), 1, buffer.size(), out);
  std::fclose(out);
}

struct Dataset {
  fs::path dir;
  std::vector<std::string> paths;
  std::uint64_t bytes = 0;
  Dataset() {
    if (!fs::exists(kFixture + "/HeliosL-1.log.gz")) return;
    dir = fs::temp_directory_path() / ("fieldlens_agentlog_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::vector<std::string> names;
    for (const char* team : {"HeliosL", "HeliosR"})
      for (int unum = 1; unum <= 11; ++unum) names.push_back(std::string(team) + "-" + std::to_string(unum) + ".log");
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < names.size();)
        write_full_game(kFixture + "/" + names[i] + ".gz", dir / names[i]);
    };
    {
      std::vector<std::jthread> pool;
      for (unsigned t = 1; t < std::max(1u, std::thread::hardware_concurrency()); ++t) pool.emplace_back(work);
      work();
    }
    for (const std::string& name : names) {
      paths.push_back((dir / name).string());
      bytes += fs::file_size(dir / name);
    }
  }
  ~Dataset() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
};

const Dataset& dataset() {
  static const Dataset d;
  return d;
}

// Resident memory now and the peak since the last reset, in MB (from /proc/self/status).
double status_mb(const char* key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.starts_with(key)) return std::stod(line.substr(std::strlen(key))) / 1024.0;
  return 0;
}
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BM_IndexAllPlayers(benchmark::State& state) {
  const Dataset& d = dataset();
  if (d.paths.empty()) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  double rss_open = 0, peak = 0;
  std::size_t entries = 0;
  for (auto _ : state) {
    reset_peak_rss();
    const auto logs = agentlog::open_logs(d.paths, static_cast<unsigned>(state.range(0)));
    state.PauseTiming();
    rss_open = status_mb("VmRSS:");
    peak = std::max(peak, status_mb("VmHWM:"));
    entries = 0;
    for (const auto& log : logs) entries += log->entries().size();
    state.ResumeTiming();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * d.bytes));
  state.counters["GB"] = static_cast<double>(d.bytes) / 1e9;
  state.counters["entries"] = static_cast<double>(entries);
  state.counters["rss_open_MB"] = rss_open;
  state.counters["peak_rss_MB"] = peak;
}
BENCHMARK(BM_IndexAllPlayers)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

struct OpenLogs {
  std::vector<std::unique_ptr<agentlog::DebugLog>> logs;
  OpenLogs() { logs = agentlog::open_logs(dataset().paths, 0); }
};
const OpenLogs& open_logs() {
  static const OpenLogs o;
  return o;
}

void BM_DecodeOneCycle(benchmark::State& state) {
  if (dataset().paths.empty()) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  const auto& logs = open_logs().logs;
  std::mt19937 rng(15);
  std::size_t messages = 0, shapes = 0, worst_lines = 0;
  for (auto _ : state) {
    const agentlog::DebugLog& log = *logs[rng() % logs.size()];
    const int cycle = static_cast<int>(rng() % 6020);
    const agentlog::CycleData data = log.decode_cycle(cycle);
    messages += data.messages.size();
    shapes += data.shapes.size();
    worst_lines = std::max(worst_lines, data.messages.size() + data.shapes.size());
    benchmark::DoNotOptimize(data.messages.data());
  }
  state.counters["lines/cycle"] =
      static_cast<double>(messages + shapes) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
  state.counters["max_lines"] = static_cast<double>(worst_lines);
}
BENCHMARK(BM_DecodeOneCycle)->Unit(benchmark::kMicrosecond);

// The largest cycle (before kick-off: 0,0 ... 0,N of one player, every stopped step).
void BM_DecodeLargestCycle(benchmark::State& state) {
  if (dataset().paths.empty()) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  const agentlog::DebugLog& log = *open_logs().logs[0];
  std::size_t lines = 0;
  for (auto _ : state) {
    const agentlog::CycleData data = log.decode_cycle(0);
    lines = data.messages.size() + data.shapes.size();
    benchmark::DoNotOptimize(data.messages.data());
  }
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_DecodeLargestCycle)->Unit(benchmark::kMicrosecond);

void BM_SearchAllPlayers(benchmark::State& state) {
  if (dataset().paths.empty()) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  const auto& logs = open_logs().logs;
  std::vector<const agentlog::DebugLog*> view;
  for (const auto& log : logs) view.push_back(log.get());
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = agentlog::search_logs(view, "no passer", agentlog::kAllLevels, static_cast<unsigned>(state.range(0))).size();
    benchmark::DoNotOptimize(hits);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * dataset().bytes));
  state.counters["hits"] = static_cast<double>(hits);
  state.counters["rss_MB"] = status_mb("VmRSS:");
}
BENCHMARK(BM_SearchAllPlayers)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// A text that never occurs: the whole 1.5 GB is scanned.
void BM_SearchAllPlayersNoMatch(benchmark::State& state) {
  if (dataset().paths.empty()) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  const auto& logs = open_logs().logs;
  std::vector<const agentlog::DebugLog*> view;
  for (const auto& log : logs) view.push_back(log.get());
  for (auto _ : state) {
    const auto hits = agentlog::search_logs(view, "no such text anywhere", agentlog::kAllLevels, 2);
    benchmark::DoNotOptimize(hits.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * dataset().bytes));
  state.counters["rss_MB"] = status_mb("VmRSS:");
}
BENCHMARK(BM_SearchAllPlayersNoMatch)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// The fixture's own 22 .log.gz (300 cycles, 73.7 MB unpacked): inflated into memory, indexed.
void BM_OpenFixtureGzip(benchmark::State& state) {
  std::vector<std::string> paths;
  for (const char* team : {"HeliosL", "HeliosR"})
    for (int unum = 1; unum <= 11; ++unum)
      paths.push_back(kFixture + "/" + team + "-" + std::to_string(unum) + ".log.gz");
  if (!fs::exists(paths[0])) {
    state.SkipWithError("game5_debug fixture absent");
    return;
  }
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    const auto logs = agentlog::open_logs(paths, static_cast<unsigned>(state.range(0)));
    bytes = 0;
    for (const auto& log : logs) bytes += log->bytes().size();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}
BENCHMARK(BM_OpenFixtureGzip)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
