#include "app/cli/bench_app.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <string_view>
#include <stdexcept>

#include "app/cli/bench_registry.h"
#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/view/decision_series.h"
#include "monitor/rcg_reader.h"
#include "app/view/game_loading.h"
#include "app/view/playback.h"
#include "app/view/timeline_source.h"

namespace fieldlens::cli::bench_app {
namespace {

enum class Motion {
  StepOneShow,  // one show further each frame (paused)
  Playing16x,   // playback at 16x, 60 frames a second: 2-3 shows a frame, the world always moves
  Static,       // the same show every frame
  PlayingEachShow,  // playing, one show further each frame: what the window computes while a game plays
};

double frames_median(const view::OverlaySet& overlays, Motion motion, bool window_path = false) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) throw std::runtime_error("no headless OpenGL: " + error);
  // As the window draws: without the static field cache (its blits are shader passes there).
  if (window_path || std::getenv("FIELDLENS_BENCH_NO_FIELD_CACHE")) renderer->renderer().use_static_field_cache(false);
  const monitor::LoadResult sample = view::load_sample();
  const view::TimelineSource source(sample.timeline);
  view::ViewState view;
  view.overlays = overlays;
  view.show_stamina = true;
  // A show with a clear attack in the middle of the sample (its goal is near the end).
  view.current = source.size() / 2;
  view::FrameStatus status;
  status.source_label = "bench";
  const auto next = [&] {
    switch (motion) {
      case Motion::StepOneShow:
        view.current = (view.current + 1) % source.size();
        break;
      case Motion::Playing16x:
        if (!view.playing) {  // the end of the sample stops playback: start again
          view.current = 0;
          view.playing = true;
          view.speed_step = static_cast<int>(view::kSpeeds.size()) - 1;
        }
        view::advance_playback(view, 1.0 / 60.0, source.size());
        break;
      case Motion::Static:
        break;
      case Motion::PlayingEachShow:
        view.playing = true;
        view.current = (view.current + 1) % source.size();
        break;
    }
  };
  for (int i = 0; i < 5; ++i) {  // shader JIT, font atlas
    next();
    renderer->frame(view, source, status);
  }
  const double cpu0 = process_cpu_ms();
  const double median = median_ms(200, [&] {
    next();
    renderer->frame(view, source, status);
    renderer->finish();
  });
  // The process's CPU (llvmpipe rasterises on its own threads): steadier than wall on a loaded machine.
  std::fprintf(stderr, "  process CPU %.2f ms a frame (201 frames)\n", (process_cpu_ms() - cpu0) / 201);
  return median;
}

view::OverlaySet only(std::initializer_list<view::Overlay> list) {
  view::OverlaySet set;
  for (const view::Overlay o : list) set.set(o, true);
  return set;
}

// Every overlay, or only those of $FIELDLENS_BENCH_OVERLAYS (a comma list), to see what each costs.
view::OverlaySet all_overlays() {
  view::OverlaySet set;
  const char* env = std::getenv("FIELDLENS_BENCH_OVERLAYS");
  if (!env) {
    for (std::size_t i = 0; i < set.on.size(); ++i) set.on[i] = true;
    return set;
  }
  std::string_view list(env);
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    const std::string_view name = list.substr(0, comma);
    if (const auto o = view::overlay_from_name(name)) set.set(*o, true);
    else if (!name.empty()) throw std::runtime_error("FIELDLENS_BENCH_OVERLAYS: unknown overlay '" + std::string(name) + "'");
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
  }
  return set;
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

// The window's frames while playing the sample at 1x, headless: one show a frame, the
// decision strip on, the static field cache off, each frame drawn over the last only where
// it changed (what the window presents with GLX_MESA_copy_sub_buffer). Prints the process
// CPU and the pixels redrawn a frame; 300 frames after 5.
namespace {
double playing_partial(const view::OverlaySet& overlays) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(1280, 800, error);
  if (!renderer) throw std::runtime_error("no headless OpenGL: " + error);
  renderer->renderer().use_static_field_cache(false);
  renderer->set_partial_redraw(true);
  const monitor::LoadResult sample = view::load_sample();
  const auto source = std::make_shared<view::TimelineSource>(sample.timeline);
  const auto formations = render::formations_for(view::ViewState{});
  if (!formations) throw std::runtime_error("no embedded formation");
  view::SeriesConfig config{*formations, {}};
  const view::DecisionSeries decisions(source, std::move(config));
  if (!decisions.wait_for(source->size(), 60000)) throw std::runtime_error("the decision series did not finish");
  view::ViewState view;
  view.playing = true;
  view.overlays = overlays;
  view::FrameStatus status;
  status.source_label = "sample";
  status.decisions = &decisions;
  const auto next = [&] {
    view.current = (view.current + 1) % source->size();
    renderer->frame(view, *source, status, 0.1f);
  };
  for (int i = 0; i < 5; ++i) next();
  constexpr int kFrames = 300;
  long pixels = 0;
  const double cpu0 = process_cpu_ms();
  timespec t0{}, t1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  const double median = median_ms(kFrames - 1, [&] {
    next();
    renderer->finish();
    for (const render::PixelRect& r : renderer->last_drawn_rects()) pixels += r.area();
  });
  const double cpu_ms = process_cpu_ms() - cpu0;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  const double main_ms = ((t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) * 1e-6) / kFrames;
  std::fprintf(stderr, "  process CPU %.2f ms a frame (this thread %.2f ms), %ld pixels redrawn a frame (%d frames)\n",
               cpu_ms / kFrames, main_ms, pixels / kFrames, kFrames);
  return median;
}

}  // namespace

double frame_playing_partial() { return playing_partial({}); }
// $FIELDLENS_BENCH_OVERLAYS picks the overlays instead, to see what each costs.
double frame_playing_defaults() {
  return playing_partial(std::getenv("FIELDLENS_BENCH_OVERLAYS") ? all_overlays() : view::opening_overlays());
}

double frame() { return frames_median({}, Motion::StepOneShow); }
double frame_static() { return frames_median({}, Motion::Static); }
double frame_heatmap() { return frames_median(only({view::Overlay::Heatmap}), Motion::StepOneShow); }
double frame_pitch_control() {
  return frames_median(only({view::Overlay::PitchControl}), Motion::PlayingEachShow, /*window_path=*/true);
}
double frame_playing_no_overlay() { return frames_median({}, Motion::PlayingEachShow, /*window_path=*/true); }
double frame_pitch_control_fine() {
  return frames_median(only({view::Overlay::PitchControl}), Motion::StepOneShow, /*window_path=*/true);
}
double frame_overlays_playing() { return frames_median(all_overlays(), Motion::Playing16x); }
double frame_overlays_static() { return frames_median(all_overlays(), Motion::Static); }

}  // namespace fieldlens::cli::bench_app
