#include "app/cli/bench_app.h"

#include <cstdio>
#include <stdexcept>

#include "app/cli/bench_registry.h"
#include "app/headless/headless_renderer.h"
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

double frame() { return frames_median(false); }
double frame_heatmap() { return frames_median(true); }

}  // namespace fieldlens::cli::bench_app
