// `fieldlens render`: the GUI's frame of one cycle (or a series) to PNG, headless (EGL).
#include "app/view/xg_models.h"
#include "app/cli/render_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/scene/scene_file.h"
#include "app/scene/scene_view.h"
#include "app/view/agent_mind.h"
#include "app/view/belief_errors.h"
#include "app/view/decision_series.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

constexpr CommandErrors kRender{"render"};

using text::terminal_safe;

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

// Not an overlay of its own: the heatmap overlay showing the "xG (fitted)" field.
constexpr std::string_view kXgOverlay = "xg";

std::string valid_overlays() {
  std::string list;
  for (const auto name : view::kOverlayNames) {
    if (!list.empty()) list += ',';
    list += name;
  }
  list += ',';
  list += kXgOverlay;
  return list;
}

std::optional<std::string> xg_model_from_options(const RenderOptions& o, view::ViewState& view) {
  if (o.xg_model.empty()) return std::nullopt;
  std::string error;
  view.xg_model = view::read_xg_model(o.xg_model, error);
  if (!view.xg_model) return "--xg-model " + error;
  return std::nullopt;
}


void progress_bar(std::ostream& err, std::size_t done, std::size_t total, int cycle) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  print(err, "\r[%.*s%*s] %zu/%zu cycle %d%s", filled, "##############################", width - filled, "",
        done, total, cycle, done == total ? "\n" : "");
}

int run_scene_render(const RenderOptions& o, view::ViewState view, int width, int height, std::ostream& out,
                     std::ostream& err) {
  if (!o.log_path.empty() || o.sample) return kRender.bad_usage(err, "--scene draws the scene's world: give no LOG or --sample");
  if (o.cycle || !o.cycles.empty()) return kRender.bad_usage(err, "--scene has one world: give no --cycle / --cycles");
  if (o.out.empty()) return kRender.bad_usage(err, "--scene needs --out FILE.png");
  auto loaded = scene::load_scene_file(o.scene_path);
  if (!loaded) return kRender.failure(err, loaded.error());
  const scene::Scene& sc = loaded.value();
  // The timeline is the scene's base world; its edits go into the what-if layer, as in the GUI.
  const std::optional<model::PlayerRef> selected = view.selected;
  scene::show_scene(sc, view);
  if (!o.select.empty()) view.selected = selected;
  const view::TimelineSource source(view::world_timeline(sc.world, sc.field, sc.player_types));
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(width, height, error);
  if (!renderer) return kRender.failure(err, "no headless OpenGL: " + error);
  view::FrameStatus status;
  status.source_label = o.scene_path;
  const headless::Image image = renderer->render(view, source, status, 3);
  if (!headless::write_png(o.out, image, error)) return kRender.failure(err, error);
  print(out, "%s\n", terminal_safe(o.out).c_str());
  return kExitOk;
}


// The view the options ask for (UI, stamina, overlays, selection); an error naming the option.
std::optional<std::string> view_from_options(const RenderOptions& o, view::ViewState& view, std::ostream& err) {
  view.show_ui = o.ui && !o.no_ui;
  view.show_stamina = o.stamina;
  std::stringstream list(o.overlays);
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name.empty()) continue;
    if (name == kXgOverlay) {  // the heatmap with the fitted xG field
      view.overlays.set(view::Overlay::Heatmap, true);
      view.overlay_options.heatmap_field = view::HeatmapField::Xg;
      continue;
    }
    const auto overlay = view::overlay_from_name(name);
    if (!overlay) return "unknown overlay '" + name + "'; valid: " + valid_overlays();
    if (!view::overlay_implemented(*overlay))
      print(err, "fieldlens render: warning: overlay '%s' is not implemented yet; drawing without it\n",
            terminal_safe(name).c_str());
    view.overlays.set(*overlay, true);
  }
  if (const auto problem = xg_model_from_options(o, view)) return problem;
  if (!o.select.empty()) {
    view.selected = parse_player(o.select);
    if (!view.selected) return "--select must be l1..l11 or r1..r11, got '" + o.select + "'";
  }
  return std::nullopt;
}

struct Frames {
  std::vector<std::pair<int, std::size_t>> shows;  // (cycle, show index)
  int first = 0, last = 0, step = 1;                // --cycles
};

// The shows to draw, from --cycle or --cycles; an exit code when none is in the log.
std::optional<int> shows_to_draw(const RenderOptions& o, const monitor::Timeline& timeline, const std::string& label,
                                 Frames& frames, std::ostream& err) {
  const auto index_of = [&](int cycle) -> std::optional<std::size_t> { return timeline.index_of(cycle, 0); };
  if (o.cycle) {
    const auto index = index_of(*o.cycle);
    if (!index)
      return kRender.bad_usage(err, "cycle " + std::to_string(*o.cycle) + " is not in " + label + " (" +
                                view::describe_range(timeline) + ")");
    frames.shows.emplace_back(*o.cycle, *index);
    return std::nullopt;
  }
  for (int c = frames.first; c <= frames.last; c += frames.step)
    if (const auto index = index_of(c)) frames.shows.emplace_back(c, *index);
  if (frames.shows.empty())
    return kRender.bad_usage(err, "no cycle of " + o.cycles + " is in " + label + " (" + view::describe_range(timeline) + ")");
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return kRender.failure(err, "cannot create " + o.out_dir + ": " + ec.message());
  return std::nullopt;
}

// The agents' debug data the frames draw from (--agent-logs), held while they are drawn.
struct AgentData {
  std::shared_ptr<const view::AgentMind> mind;
  std::unique_ptr<view::BeliefErrorSeries> errors;
};

bool open_agent_data(const std::string& folder, const monitor::LoadResult& loaded,
                     const std::shared_ptr<view::TimelineSource>& source, const view::ViewState& view,
                     view::FrameStatus& status, AgentData& agent, std::ostream& err) {
  const model::WorldState last = loaded.timeline->world(loaded.timeline->size() - 1);
  std::string error;
  agent.mind = view::load_agent_mind(folder, {last.teams[0].name, last.teams[1].name}, error);
  if (!agent.mind) {
    kRender.failure(err, "--agent-logs: " + error);
    return false;
  }
  for (const std::string& problem : agent.mind->problems()) print(err, "fieldlens render: %s\n", terminal_safe(problem).c_str());
  status.agent = agent.mind.get();
  if (view.show_ui && view.selected) {  // the Agent panel's belief-error strip, computed first
    agent.errors = std::make_unique<view::BeliefErrorSeries>(agent.mind, source, *view.selected);
    agent.errors->wait(600000);
    status.belief_errors = agent.errors.get();
  }
  return true;
}

// Draws each show to its PNG (a progress bar for a series); the exit code.
int draw_frames(const RenderOptions& o, view::ViewState view, const monitor::LoadResult& loaded,
                const std::string& label, const Frames& frames, int width, int height, std::ostream& out,
                std::ostream& err) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(width, height, error);
  if (!renderer) return kRender.failure(err, "no headless OpenGL: " + error);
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
  AgentData agent;
  if (!o.agent_logs.empty() && !open_agent_data(o.agent_logs, loaded, source, view, status, agent, err))
    return kExitFailure;
  std::size_t done = 0;
  for (const auto& [cycle, index] : frames.shows) {
    view.current = index;
    const headless::Image image = renderer->render(view, *source, status, 3);
    std::string path = o.out;
    if (!o.cycle) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", cycle);
      path = (std::filesystem::path(o.out_dir) / name).string();
    }
    if (!headless::write_png(path, image, error)) {
      if (done > 0) print(err, "\n");
      return kRender.failure(err, error);
    }
    ++done;
    if (o.cycle) print(out, "%s\n", terminal_safe(path).c_str());
    else progress_bar(err, done, frames.shows.size(), cycle);
  }
  if (!o.cycle) print(out, "%zu frames in %s\n", done, terminal_safe(o.out_dir).c_str());
  return kExitOk;
}

}  // namespace

int run_render(const RenderOptions& o, std::ostream& out, std::ostream& err) {
  const bool scene = !o.scene_path.empty();
  if (!scene && o.sample == !o.log_path.empty())
    return kRender.bad_usage(err, "give a LOG, --sample or --scene FILE.json (exactly one)");
  if (!scene && o.cycle.has_value() == !o.cycles.empty())
    return kRender.bad_usage(err, "give --cycle N or --cycles A:B:STEP (exactly one)");
  if (o.cycle && o.out.empty()) return kRender.bad_usage(err, "--cycle needs --out FILE.png");
  if (!o.cycles.empty() && o.out_dir.empty()) return kRender.bad_usage(err, "--cycles needs --out-dir DIR");
  int width = 0, height = 0;
  if (!parse_size(o.size, width, height)) return kRender.bad_usage(err, "--size must be WxH (16..8192), got '" + o.size + "'");
  Frames frames;
  if (!o.cycles.empty() && !parse_series(o.cycles, frames.first, frames.last, frames.step))
    return kRender.bad_usage(err, "--cycles must be A:B or A:B:STEP with A <= B and STEP > 0, got '" + o.cycles + "'");
  view::ViewState view;
  if (const auto problem = view_from_options(o, view, err)) return kRender.bad_usage(err, *problem);
  if (scene && !o.agent_logs.empty()) return kRender.bad_usage(err, "--agent-logs draws a game log's agents: give a LOG, not --scene");
  if (scene) return run_scene_render(o, std::move(view), width, height, out, err);

  const monitor::LoadResult loaded = o.sample ? view::load_sample() : monitor::load_rcg_file(o.log_path);
  const std::string label = o.sample ? view::sample_name() : o.log_path;
  if (loaded.error)
    print(err, "fieldlens render: %s: %s%s\n", terminal_safe(label).c_str(), terminal_safe(loaded.error->message).c_str(),
          loaded.timeline->empty() ? "" : " (keeping the shows read before it)");
  if (loaded.timeline->empty()) return kRender.failure(err, label + " has no shows");
  if (const auto failed = shows_to_draw(o, *loaded.timeline, label, frames, err)) return *failed;
  return draw_frames(o, std::move(view), loaded, label, frames, width, height, out, err);
}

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
  cmd->add_option("--xg-model", options->xg_model,
                  "The model of the xG heatmap (--overlays xg), a `fieldlens analyse --save-model` file "
                  "(default: the bundled one)");
  cmd->add_option("--select", options->select, "Select a player, e.g. l7 or r10 (the heatmap's shooter)");
  cmd->add_flag("--ui,!--no-ui", options->ui, "Draw menus, panels and the timeline (default) or the field only");
  cmd->add_flag("--stamina", options->stamina, "Draw stamina bars under the players");
  cmd->add_option("--out", options->out, "Output PNG (with --cycle)");
  cmd->add_option("--out-dir", options->out_dir, "Output folder (with --cycles): frame_CCCCC.png");
  cmd->add_option("--agent-logs", options->agent_logs,
                  "Folder of the agents' TEAM-UNUM.log / .dcl (plain or .gz): overlays agent, belief; the Agent panel");
  cmd->callback([&run, options] { run = [options] { return run_render(*options, std::cout, std::cerr); }; });
}

}  // namespace fieldlens::cli
