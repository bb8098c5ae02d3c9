// `fieldlens render`: the GUI's frame of one cycle (or a series) to PNG, headless (EGL).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.h"
#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/scene/scene_file.h"
#include "app/scene/scene_view.h"
#include "app/view/decision_series.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

namespace fieldlens::cli {
namespace {

struct RenderOptions {
  std::string log_path;
  bool sample = false;
  std::string scene_path;
  std::optional<int> cycle;
  std::string cycles;  // A:B:STEP
  std::string size = "1280x800";
  std::string overlays;
  std::string select;
  bool ui = true;
  bool no_ui = false;
  bool stamina = false;
  std::string out;
  std::string out_dir;
};

bool parse_size(const std::string& text, int& w, int& h) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof()) return false;
  return w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

bool parse_series(const std::string& text, int& a, int& b, int& step) {
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  step = 1;
  if (!(in >> a >> c1 >> b) || c1 != ':') return false;
  if (!in.eof()) {
    if (!(in >> c2 >> step) || c2 != ':' || !in.eof()) return false;
  }
  return step > 0 && b >= a;
}

std::optional<model::PlayerRef> parse_player(const std::string& text) {
  if (text.size() < 2) return std::nullopt;
  const auto side = model::side_from_char(text[0]);
  if (!side) return std::nullopt;
  try {
    std::size_t used = 0;
    const int unum = std::stoi(text.substr(1), &used);
    if (used != text.size() - 1 || unum < 1 || unum > model::kMaxPlayersPerSide) return std::nullopt;
    return model::PlayerRef{*side, unum};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string valid_overlays() {
  std::string list;
  for (const auto name : view::kOverlayNames) list += (list.empty() ? "" : ",") + std::string(name);
  return list;
}

int bad_usage(const std::string& message) {
  std::fprintf(stderr, "fieldlens render: %s\n", message.c_str());
  return kExitBadUsage;
}

void progress_bar(std::size_t done, std::size_t total, int cycle) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu cycle %d", filled, "##############################", width - filled, "",
               done, total, cycle);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int run_scene_render(const RenderOptions& o, view::ViewState view, int width, int height) {
  if (!o.log_path.empty() || o.sample) return bad_usage("--scene draws the scene's world: give no LOG or --sample");
  if (o.cycle || !o.cycles.empty()) return bad_usage("--scene has one world: give no --cycle / --cycles");
  if (o.out.empty()) return bad_usage("--scene needs --out FILE.png");
  auto loaded = scene::load_scene_file(o.scene_path);
  if (!loaded) {
    std::fprintf(stderr, "fieldlens render: %s\n", loaded.error().c_str());
    return kExitFailure;
  }
  const scene::Scene& sc = loaded.value();
  // The timeline is the scene's base world; its edits go into the what-if layer, as in the GUI.
  const std::optional<model::PlayerRef> selected = view.selected;
  scene::show_scene(sc, view);
  if (!o.select.empty()) view.selected = selected;
  const view::TimelineSource source(view::world_timeline(sc.world, sc.field, sc.player_types));
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(width, height, error);
  if (!renderer) {
    std::fprintf(stderr, "fieldlens render: no headless OpenGL: %s\n", error.c_str());
    return kExitFailure;
  }
  view::FrameStatus status;
  status.source_label = o.scene_path;
  const headless::Image image = renderer->render(view, source, status, 3);
  if (!headless::write_png(o.out, image, error)) {
    std::fprintf(stderr, "fieldlens render: %s\n", error.c_str());
    return kExitFailure;
  }
  std::printf("%s\n", o.out.c_str());
  return kExitOk;
}

int run_render(const RenderOptions& o) {
  const bool scene = !o.scene_path.empty();
  if (!scene && o.sample == !o.log_path.empty())
    return bad_usage("give a LOG, --sample or --scene FILE.json (exactly one)");
  if (!scene && o.cycle.has_value() == !o.cycles.empty())
    return bad_usage("give --cycle N or --cycles A:B:STEP (exactly one)");
  if (o.cycle && o.out.empty()) return bad_usage("--cycle needs --out FILE.png");
  if (!o.cycles.empty() && o.out_dir.empty()) return bad_usage("--cycles needs --out-dir DIR");
  int width = 0, height = 0;
  if (!parse_size(o.size, width, height)) return bad_usage("--size must be WxH (16..8192), got '" + o.size + "'");
  int first = 0, last = 0, step = 1;
  if (!o.cycles.empty() && !parse_series(o.cycles, first, last, step))
    return bad_usage("--cycles must be A:B or A:B:STEP with A <= B and STEP > 0, got '" + o.cycles + "'");

  view::ViewState view;
  view.show_ui = o.ui && !o.no_ui;
  view.show_stamina = o.stamina;
  if (!o.overlays.empty()) {
    std::stringstream list(o.overlays);
    std::string name;
    while (std::getline(list, name, ',')) {
      if (name.empty()) continue;
      const auto overlay = view::overlay_from_name(name);
      if (!overlay) return bad_usage("unknown overlay '" + name + "'; valid: " + valid_overlays());
      if (!view::overlay_implemented(*overlay))
        std::fprintf(stderr, "fieldlens render: warning: overlay '%s' is not implemented yet; drawing without it\n",
                     name.c_str());
      view.overlays.set(*overlay, true);
    }
  }
  if (!o.select.empty()) {
    view.selected = parse_player(o.select);
    if (!view.selected) return bad_usage("--select must be l1..l11 or r1..r11, got '" + o.select + "'");
  }
  if (scene) return run_scene_render(o, std::move(view), width, height);

  const monitor::LoadResult loaded = o.sample ? view::load_sample() : monitor::load_rcg_file(o.log_path);
  const std::string label = o.sample ? view::sample_name() : o.log_path;
  if (loaded.error)
    std::fprintf(stderr, "fieldlens render: %s: %s%s\n", label.c_str(), loaded.error->message.c_str(),
                 loaded.timeline->empty() ? "" : " (keeping the shows read before it)");
  const monitor::Timeline& timeline = *loaded.timeline;
  if (timeline.empty()) {
    std::fprintf(stderr, "fieldlens render: %s has no shows\n", label.c_str());
    return kExitFailure;
  }

  std::vector<std::pair<int, std::size_t>> frames;  // (cycle, show index)
  const auto index_of = [&](int cycle) -> std::optional<std::size_t> { return timeline.index_of(cycle, 0); };
  if (o.cycle) {
    const auto index = index_of(*o.cycle);
    if (!index) return bad_usage("cycle " + std::to_string(*o.cycle) + " is not in " + label + " (" +
                                 view::describe_range(timeline) + ")");
    frames.emplace_back(*o.cycle, *index);
  } else {
    for (int c = first; c <= last; c += step)
      if (const auto index = index_of(c)) frames.emplace_back(c, *index);
    if (frames.empty())
      return bad_usage("no cycle of " + o.cycles + " is in " + label + " (" + view::describe_range(timeline) + ")");
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) {
      std::fprintf(stderr, "fieldlens render: cannot create %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
      return kExitFailure;
    }
  }

  std::string error;
  auto renderer = headless::HeadlessRenderer::create(width, height, error);
  if (!renderer) {
    std::fprintf(stderr, "fieldlens render: no headless OpenGL: %s\n", error.c_str());
    return kExitFailure;
  }
  const auto source = std::make_shared<view::TimelineSource>(loaded.timeline);
  view::FrameStatus status;
  status.source_label = label;
  // The window's decision strip, with the whole log decided first (~80 ms a game).
  std::unique_ptr<view::DecisionSeries> decisions;
  if (const auto formations = render::formations_for(view); view.show_ui && formations) {
    view::SeriesConfig config{*formations, view::model_params(view)};
    decisions = std::make_unique<view::DecisionSeries>(source, std::move(config));
    decisions->wait_for(source->size(), 600000);
    status.decisions = decisions.get();
  }
  std::size_t done = 0;
  for (const auto& [cycle, index] : frames) {
    view.current = index;
    const headless::Image image = renderer->render(view, *source, status, 3);
    std::string path = o.out;
    if (!o.cycle) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", cycle);
      path = (std::filesystem::path(o.out_dir) / name).string();
    }
    if (!headless::write_png(path, image, error)) {
      std::fprintf(stderr, "\nfieldlens render: %s\n", error.c_str());
      return kExitFailure;
    }
    ++done;
    if (o.cycle) std::printf("%s\n", path.c_str());
    else progress_bar(done, frames.size(), cycle);
  }
  if (!o.cycle) std::printf("%zu frames in %s\n", done, o.out_dir.c_str());
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = root.add_subcommand("render", "Render the viewer's frame of a cycle to PNG, headless (no display needed)");
  cmd->add_option("log", options->log_path, "Game log (.rcg or .rcg.gz)");
  cmd->add_flag("--sample", options->sample, "Use the bundled sample game instead of a log");
  cmd->add_option("--scene", options->scene_path,
                  "A what-if scene (JSON): draws its world with its edits applied (needs --out)");
  cmd->add_option("--cycle", options->cycle, "The cycle to draw (its first show)");
  cmd->add_option("--cycles", options->cycles, "A series A:B[:STEP] (needs --out-dir)");
  cmd->add_option("--size", options->size, "Frame size WxH")->capture_default_str();
  cmd->add_option("--overlays", options->overlays, "Comma list of: " + valid_overlays());
  cmd->add_option("--select", options->select, "Select a player, e.g. l7 or r10 (the heatmap's shooter)");
  cmd->add_flag("--ui,!--no-ui", options->ui, "Draw menus, panels and the timeline (default) or the field only");
  cmd->add_flag("--stamina", options->stamina, "Draw stamina bars under the players");
  cmd->add_option("--out", options->out, "Output PNG (with --cycle)");
  cmd->add_option("--out-dir", options->out_dir, "Output folder (with --cycles): frame_CCCCC.png");
  cmd->callback([&run, options] { run = [options] { return run_render(*options); }; });
}

}  // namespace fieldlens::cli
