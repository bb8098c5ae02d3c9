#include "app/cli/bench_registry.h"

#include <algorithm>
#include <chrono>
#include <ctime>

#include "app/cli/bench_analyse.h"
#include "app/cli/bench_app.h"
#include "app/cli/bench_monitor.h"
#include "app/cli/bench_model.h"

namespace fieldlens::cli {

const std::vector<BenchCase>& bench_cases() {
  static const std::vector<BenchCase> cases = {
      {"grid_s", "S + xi over 1050x680 cells, 11 opponents (vectorised ShootingGrid)",
       bench_model::grid_s},
      {"grid_scalar", "the same grid, scalar double loop (the oracle)", bench_model::grid_scalar},
      {"grid_d", "Defensive over 1050x680 cells (vectorised ShootingGrid)", bench_model::grid_d},
      {"decide_all", "decide_all: possession and 22 decisions", bench_model::decide_all},
      {"frame", "headless frame 1280x800, full UI, sample game, no overlays (median of 200)",
       bench_app::frame},
      {"frame_static", "the same frame, the same show every frame", bench_app::frame_static},
      {"frame_playing_partial",
       "the window's frame playing the sample at 1x: drawn only where it changed, decision strip on (median of 300)",
       bench_app::frame_playing_partial},
      {"frame_playing_defaults",
       "the same with the first-run defaults' overlays: heatmap (recomputed every show), arcs, decisions",
       bench_app::frame_playing_defaults},
      {"frame_heatmap", "the same frame with the GPU heatmap recomputed every frame", bench_app::frame_heatmap},
      {"frame_pitch_control",
       "the window's frame playing with pitch control (22 players, 0.4 m grid) recomputed every frame",
       bench_app::frame_pitch_control},
      {"frame_playing_no_overlay", "the same playing frame without any overlay (the baseline)",
       bench_app::frame_playing_no_overlay},
      {"frame_pitch_control_fine", "pitch control on the paused 0.2 m grid, recomputed every frame (stepping)",
       bench_app::frame_pitch_control_fine},
      {"decision_series", "the decision strip's series of a whole log on its thread (sample; $FIELDLENS_BENCH_LOG=PATH)",
       bench_app::decision_series},
      {"frame_overlays_playing", "every overlay on, playing at 16x: the world changes every frame (median of 200)",
       bench_app::frame_overlays_playing},
      {"frame_overlays_static", "every overlay on, the same show every frame (median of 200)",
       bench_app::frame_overlays_static},
      {"log_load", "parse a game log into a Timeline (embedded sample; $FIELDLENS_BENCH_LOG=PATH)",
       bench_monitor::log_load},
      {"analyse_corpus", "fieldlens analyse over $FIELDLENS_BENCH_CORPUS (the 8 corpus games), one process",
       bench_analyse::analyse_corpus},
      // Other areas: one line each here, e.g. {"log_load", "...", bench_monitor::log_load},
  };
  return cases;
}

double median_ms(int repetitions, const std::function<void()>& body) {
  using clock = std::chrono::steady_clock;
  body();  // warm-up: page faults, caches
  std::vector<double> ms;
  ms.reserve(repetitions);
  for (int i = 0; i < std::max(repetitions, 1); ++i) {
    const auto start = clock::now();
    body();
    ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - start).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

}  // namespace fieldlens::cli
