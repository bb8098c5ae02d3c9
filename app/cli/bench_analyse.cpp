#include "app/cli/bench_analyse.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "app/cli/analyse_command.h"
#include "app/cli/bench_registry.h"
#include "monitor/rcg_reader.h"
#include "monitor/shot_reading.h"

namespace fieldlens::cli::bench_analyse {

double analyse_corpus() {
  const char* dir = std::getenv("FIELDLENS_BENCH_CORPUS");
  if (dir == nullptr || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "analyse_corpus: set FIELDLENS_BENCH_CORPUS to a folder of logs (the fixtures' corpus/)\n");
    return std::numeric_limits<double>::quiet_NaN();
  }
  unsigned jobs = 0;
  if (const char* j = std::getenv("FIELDLENS_BENCH_JOBS")) jobs = static_cast<unsigned>(std::strtoul(j, nullptr, 10));
  AnalyseOptions o;
  o.inputs = {dir};
  o.json = true;
  o.jobs = jobs;
  std::size_t out_bytes = 0;
  const double whole = median_ms(5, [&] {
    std::ostringstream out, err;
    run_analyse(o, out, err);
    out_bytes = out.str().size();
  });

  // The parts, each alone: every log loaded (the same pool shape), shots over loaded
  // timelines on one thread, the calibration of the rows.
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().string().ends_with(".rcg.gz") || e.path().string().ends_with(".rcg")) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned pool = std::clamp<unsigned>(jobs ? jobs : cores, 1, std::max<std::size_t>(files.size(), 1));
  std::vector<std::shared_ptr<monitor::Timeline>> timelines(files.size());
  const double loads = median_ms(3, [&] {
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < files.size();)
        timelines[i] = monitor::load_rcg_file(files[i], {}, std::max(1u, cores / pool)).timeline;
    };
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < pool; ++t) threads.emplace_back(work);
    work();
    for (auto& t : threads) t.join();
  });
  std::vector<ShotRow> rows;
  const double shots = median_ms(3, [&] {
    rows.clear();
    for (std::size_t i = 0; i < files.size(); ++i)
      for (const model::Shot& s : monitor::read_shots(*timelines[i], model::ModelParams{}).shots)
        rows.push_back(shot_row(s, files[i], 1.0, nullptr));
  });
  sort_rows(rows);
  const double calibration = median_ms(3, [&] { summarise(rows); });
  std::fprintf(stderr,
               "analyse_corpus: %zu logs, %zu shots, jobs %u: whole %.1f ms wall (JSON %zu bytes); loads alone "
               "%.1f ms wall, shots alone (1 thread) %.1f ms, calibration alone %.1f ms\n",
               files.size(), rows.size(), pool, whole, out_bytes, loads, shots, calibration);
  return whole;
}

}  // namespace fieldlens::cli::bench_analyse
