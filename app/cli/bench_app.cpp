#include "app/cli/bench_app.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "app/cli/bench_registry.h"
#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/view/decision_series.h"
#include "monitor/rcg_reader.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens::cli::bench_app {
namespace {

double frames_median(bool heatmap) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) throw std::runtime_error("no headless OpenGL: " + error);
  const monitor::LoadResult sample = view::load_sample();
  const view::TimelineSource source(sample.timeline);
  view::ViewState view;
  view.overlays.set(view::Overlay::Heatmap, heatmap);
  view.show_stamina = true;
  render::FrameStatus status;
  status.source_label = "bench";
  for (int i = 0; i < 5; ++i) renderer->frame(view, source, status);  // shader JIT, font atlas
  return median_ms(200, [&] {
    view.current = (view.current + 1) % source.size();
    renderer->frame(view, source, status);
    renderer->finish();
  });
}

}  // namespace

double decision_series() {
  const char* path = std::getenv("FIELDLENS_BENCH_LOG");
  const monitor::LoadResult loaded = path ? monitor::load_rcg_file(path) : view::load_sample();
  if (loaded.timeline->empty()) throw std::runtime_error(std::string(path ? path : "the sample") + " has no shows");
  if (!render::default_formation()) throw std::runtime_error("no embedded formation");
  const auto source = std::make_shared<view::TimelineSource>(loaded.timeline);
  const model::Formation& f = *render::default_formation();
  const double ms = median_ms(5, [&] {
    view::DecisionSeries series(source, view::SeriesConfig{{f, f}, {}});
    if (!series.wait_for(source->size(), 600000)) throw std::runtime_error("the series did not finish");
  });
  std::fprintf(stderr, "decision_series: %zu shows, %.2f us a show\n", source->size(), ms * 1000 / source->size());
  return ms;
}

double frame() { return frames_median(false); }
double frame_heatmap() { return frames_median(true); }

}  // namespace fieldlens::cli::bench_app
