// Headless frame time of the viewer (EGL surfaceless, llvmpipe): the sample game at
// 1280x800 with the full UI, stepping one show per frame, glFinish inside the timing.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "app/headless/headless_renderer.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace {

// CPU seconds of the whole process (llvmpipe rasterises on its own threads, which Google
// Benchmark's CPU column, the main thread's, does not see).
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

void frame(benchmark::State& state, bool ui, bool heatmap, bool playing = false, bool trails = false) {
  std::string error;
  auto renderer = fieldlens::headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  const auto sample = fieldlens::view::load_sample();
  const fieldlens::view::TimelineSource source(sample.timeline);
  fieldlens::view::ViewState view;
  view.show_ui = ui;
  view.overlays.set(fieldlens::view::Overlay::Heatmap, heatmap);
  view.playing = playing;  // the heatmap drops to its 0.2 m grid while playing
  if (trails) {  // a new show every frame: the trails are read again each time (50 cycles)
    view.overlays.set(fieldlens::view::Overlay::Trails, true);
    view.selected = model::PlayerRef{model::Side::Right, 9};
  }
  fieldlens::view::FrameStatus status;
  for (int i = 0; i < 5; ++i) renderer->frame(view, source, status);
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    view.current = (view.current + 1) % source.size();
    renderer->frame(view, source, status);
    renderer->finish();
  }
  state.counters["process_cpu_ms"] =
      benchmark::Counter((process_cpu_seconds() - cpu0) * 1000.0 / static_cast<double>(state.iterations()));
}

void BM_FrameFullUi(benchmark::State& s) { frame(s, true, false); }
void BM_FrameFieldOnly(benchmark::State& s) { frame(s, false, false); }
void BM_FrameFullUiHeatmap(benchmark::State& s) { frame(s, true, true); }
BENCHMARK(BM_FrameFullUi)->Unit(benchmark::kMillisecond)->Iterations(200)->Repetitions(3)->ReportAggregatesOnly();
BENCHMARK(BM_FrameFieldOnly)->Unit(benchmark::kMillisecond)->Iterations(200);
void BM_FrameFullUiHeatmapPlaying(benchmark::State& s) { frame(s, true, true, true); }
BENCHMARK(BM_FrameFullUiHeatmap)->Unit(benchmark::kMillisecond)->Iterations(100);
BENCHMARK(BM_FrameFullUiHeatmapPlaying)->Unit(benchmark::kMillisecond)->Iterations(100);
void BM_FrameFullUiTrails(benchmark::State& s) { frame(s, true, false, false, true); }
BENCHMARK(BM_FrameFullUiTrails)->Unit(benchmark::kMillisecond)->Iterations(200)->Repetitions(3)->ReportAggregatesOnly();

}  // namespace

BENCHMARK_MAIN();
