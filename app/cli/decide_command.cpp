// `fieldlens decide`: the model's decisions for one world (a log's show or a scene file),
// as JSON or a readable table.
#include "app/cli/decide_command.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "app/cli/decision_json.h"
#include "app/scene/embedded_formations.h"
#include "app/scene/scene_file.h"
#include "app/scene/scene_from_log.h"
#include "model/decision_text.h"
#include "model/pitch_control.h"
#include "model/world_decisions.h"
#include "monitor/rcg_reader.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

constexpr CommandErrors kDecide{"decide"};

using text::terminal_safe;


std::optional<int> parse_count(std::string_view text) {
  int value = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0)
    return std::nullopt;
  return value;
}

struct CycleArg {
  int cycle = 0;
  std::optional<int> sub_step;
};
std::optional<CycleArg> parse_cycle(const std::string& text) {
  const auto dot = text.find('.');
  const auto cycle = parse_count(std::string_view(text).substr(0, dot));
  if (!cycle) return std::nullopt;
  if (dot == std::string::npos) return CycleArg{*cycle, std::nullopt};
  const auto sub = parse_count(std::string_view(text).substr(dot + 1));
  if (!sub) return std::nullopt;
  return CycleArg{*cycle, *sub};
}

// What decide runs on, from either input.
struct Input {
  model::WorldState world;
  model::FieldGeometry field;
  model::PlayerTypes types;
  model::ModelParams params;
  std::string formation_l = "4-4-2", formation_r = "4-4-2";
  nlohmann::json source;
  std::optional<scene::Scene> pending_scene;  // --save-scene: written once params are final
};


// JSON writes a non-finite number (a broken show) as null: print it as nan, never throw.
double num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

void print_table(std::ostream& out, const model::WorldState& world, const model::WorldDecisions& d,
                 const nlohmann::json& decided) {
  print(out, "cycle %d (%s): possession %s, ball (%.2f, %.2f)", world.cycle,
        std::string(model::play_mode_name(world.play_mode)).c_str(),
        d.possession.side ? side_text(*d.possession.side).c_str() : "none",
        world.ball.position.x(), world.ball.position.y());
  if (d.holder)
    print(out, ", ball holder %s %d (%s)\n", side_text(d.holder->player.side).c_str(),
          d.holder->player.unum, d.holder->can_kick ? "can kick" : "cannot kick");
  else
    print(out, ", no ball holder\n");
  print(out, "%-4s %4s %7s %7s %6s %6s %2s %7s %9s  %-9s %-15s %4s  %s\n", "side", "unum", "x", "y",
        "d", "alpha", "xi", "S", "D", "decision", "target", "pass", "reason");
  for (const auto& p : decided["players"]) {
    std::string target = "-";
    if (p["target"].is_array()) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", num(p["target"][0]), num(p["target"][1]));
      target = buf;
    }
    const std::string pass = p["pass_to"].is_null() ? "-" : std::to_string(p["pass_to"].get<int>());
    print(out, "%-4s %4d %7.2f %7.2f %6.2f %6.3f %2d %7.4f %9.3g  %-9s %-15s %4s  %s\n",
          p["side"].get<std::string>().c_str(), p["unum"].get<int>(), num(p["x"]),
          num(p["y"]), num(p["d"]), num(p["alpha"]), p["xi"].get<int>(),
          num(p["shooting_success"]), num(p["defensive"]), p["decision"].get<std::string>().c_str(),
          target.c_str(), pass.c_str(), p["reason"].get<std::string>().c_str());
  }
}

// What is wrong with the options, before any file is read; nothing when they are fine.
std::optional<std::string> usage_problem(const DecideOptions& o) {
  const bool from_log = !o.log_path.empty(), from_scene = !o.scene_path.empty();
  if (from_log == from_scene) return "give either a LOG or --scene FILE (one of them)";
  if (from_scene && !o.cycle.empty()) return "--cycle applies to a log; a scene file holds one world";
  if (from_scene && !o.save_scene.empty()) return "--save-scene applies to a log (a scene is saved already)";
  if (from_log && o.cycle.empty()) return "--cycle N (or N.K) is required with a log";
  const auto negative = [](const std::optional<double>& v) { return v && (!std::isfinite(*v) || *v < 0); };
  if (negative(o.shoot_threshold)) return "--shoot-threshold must be a finite number >= 0";
  if (o.d_unit && (!std::isfinite(*o.d_unit) || *o.d_unit <= 0)) return "--d-unit must be a finite number > 0";
  if (negative(o.press_radius)) return "--press-radius must be a finite number >= 0";
  if (negative(o.trust_threshold)) return "--trust-threshold must be a finite number >= 0";
  for (const auto* f : {&o.formation_l, &o.formation_r})
    if (*f && !scene::embedded_formation(**f))
      return std::string(f == &o.formation_l ? "--formation-l" : "--formation-r") + ": " +
             scene::embedded_formation(**f).error();
  if (from_log && !parse_cycle(o.cycle))
    return "--cycle: expected N or N.K (non-negative integers), not '" + o.cycle + "'";
  return std::nullopt;
}

// The scene file's world, field, types, parameters and formations; an exit code if it fails.
std::optional<int> read_scene(const DecideOptions& o, Input& in, std::ostream& err) {
  auto loaded = scene::load_scene_file(o.scene_path);
  if (!loaded) return kDecide.failure(err, loaded.error());
  const scene::Scene& s = *loaded;
  in.world = s.edited_world();
  in.field = s.field;
  in.types = s.player_types;
  in.params = s.params;
  in.formation_l = s.formation_l;
  in.formation_r = s.formation_r;
  in.source = {{"scene", o.scene_path}, {"edits", s.what_if.edited_objects().size()}};
  return std::nullopt;
}

// The log's show at --cycle N[.K] (and, with --save-scene, the scene to write of it); an exit
// code when there is no such show.
std::optional<int> read_log_show(const DecideOptions& o, Input& in, std::ostream& err) {
  const CycleArg cycle = *parse_cycle(o.cycle);
  const monitor::LoadResult r = monitor::load_rcg_file(o.log_path);
  const monitor::Timeline& t = *r.timeline;
  int count = 0;
  while (t.index_of(cycle.cycle, count)) ++count;
  const int sub = cycle.sub_step.value_or(0);
  const auto index = t.index_of(cycle.cycle, sub);
  if (!index) {
    if (r.error) return kDecide.failure(err, o.log_path + ": " + r.error->message + " (no show at cycle " + o.cycle +
                                         " before the fault)");
    if (t.empty()) return kDecide.failure(err, o.log_path + ": no shows in the log");
    if (count > 0)
      return kDecide.bad_usage(err, "cycle " + std::to_string(cycle.cycle) + " has sub-steps 0.." +
                                std::to_string(count - 1) + " only, not " + std::to_string(sub));
    return kDecide.bad_usage(err, "cycle " + std::to_string(cycle.cycle) + " is not in " + o.log_path + " (shows from cycle " +
                              std::to_string(t.key(0).cycle) + " to " + std::to_string(t.key(t.size() - 1).cycle) +
                              ")");
  }
  if (r.error)
    print(err, "fieldlens decide: warning: %s: %s (the show asked for loaded before it)\n",
          terminal_safe(o.log_path).c_str(), terminal_safe(r.error->message).c_str());
  if (count > 1 && !cycle.sub_step)
    print(err, "fieldlens decide: cycle %d has %d shows (a stoppage); using sub-step 0, pick one with --cycle %d.K\n",
          cycle.cycle, count, cycle.cycle);
  in.world = t.world(*index);
  const monitor::GameParams gp = t.params();
  in.field = gp.geometry;
  in.types = gp.player_types;
  in.source = {{"log", o.log_path}, {"cycle", cycle.cycle}, {"sub_step", sub}, {"sub_steps", count}};
  if (!o.save_scene.empty()) {
    scene::Scene s = scene::scene_from_show(t, *index, o.log_path);
    if (o.formation_l) s.formation_l = *o.formation_l;
    if (o.formation_r) s.formation_r = *o.formation_r;
    in.pending_scene = std::move(s);
  }
  return std::nullopt;
}

// The command line's parameters and formations over the input's.
void apply_options(const DecideOptions& o, Input& in) {
  if (o.shoot_threshold) in.params.shoot_threshold = *o.shoot_threshold;
  if (o.d_unit) in.params.d_unit = *o.d_unit;
  if (o.press_radius) in.params.press_radius = *o.press_radius;
  if (o.trust_threshold) in.params.trust_threshold = *o.trust_threshold;
  if (o.formation_l) in.formation_l = *o.formation_l;
  if (o.formation_r) in.formation_r = *o.formation_r;
}

// Each player's dominant area in m^2 (docs/pitch-control.md "controlled_area"): over the
// players on the pitch (those `players` lists) they add up to the pitch's area.
void add_controlled_areas(const Input& in, nlohmann::json& players) {
  const std::vector<model::SideRunner> runners = model::side_runners(in.world, in.types);
  const std::vector<double> areas = model::controlled_areas(runners, in.field);
  for (nlohmann::json& p : players)
    for (std::size_t i = 0; i < runners.size(); ++i)
      if (p["side"] == side_text(runners[i].player.side) && p["unum"] == runners[i].player.unum)
        p["controlled_area"] = areas[i];
}

nlohmann::json decided_json(const Input& in, const model::WorldDecisions& decisions) {
  nlohmann::json decided = decisions_to_json(in.world, decisions, in.field, in.types, in.params);
  add_controlled_areas(in, decided["players"]);
  decided["source"] = in.source;
  if (in.source.contains("sub_step")) decided["sub_step"] = in.source["sub_step"];
  decided["params"] = {{"shoot_threshold", in.params.shoot_threshold},
                       {"d_unit", in.params.d_unit},
                       {"press_radius", in.params.press_radius},
                       {"trust_threshold", in.params.trust_threshold}};
  decided["formations"] = {{"l", in.formation_l}, {"r", in.formation_r}};
  return decided;
}

}  // namespace

int run_decide(const DecideOptions& o, std::ostream& out, std::ostream& err) {
  if (const auto problem = usage_problem(o)) return kDecide.bad_usage(err, *problem);
  Input in;
  if (const auto failed = o.scene_path.empty() ? read_log_show(o, in, err) : read_scene(o, in, err)) return *failed;
  apply_options(o, in);
  if (in.pending_scene) {
    in.pending_scene->params = in.params;
    const std::string error = scene::save_scene_file(*in.pending_scene, o.save_scene);
    if (!error.empty()) return kDecide.failure(err, error);
  }
  const auto fl = scene::embedded_formation(in.formation_l);
  const auto fr = scene::embedded_formation(in.formation_r);
  if (!fl) return kDecide.failure(err, "formation l: " + fl.error());
  if (!fr) return kDecide.failure(err, "formation r: " + fr.error());
  const model::WorldDecisions decisions = model::decide_all(in.world, in.field, in.types, {*fl, *fr}, in.params);
  const nlohmann::json decided = decided_json(in, decisions);
  if (o.json) {
    out << text::json_dump(decided) << "\n";
    out.flush();
  } else {
    print_table(out, in.world, decisions, decided);
  }
  return kExitOk;
}

void add_decide_command(CLI::App& root, CommandRunner& run) {
  auto o = std::make_shared<DecideOptions>();
  CLI::App* cmd = root.add_subcommand(
      "decide", "The model's decision for every player of one world (a log's cycle or a scene)");
  cmd->add_option("log", o->log_path, "Game log (.rcg / .rcg.gz)");
  cmd->add_option("--scene", o->scene_path, "What-if scene file (JSON) instead of a log");
  cmd->add_option("--cycle", o->cycle,
                  "Cycle of the log: N (the first show of it) or N.K (sub-step K of a stoppage)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->add_option("--save-scene", o->save_scene,
                  "Also write the log's world as a what-if scene file (JSON) to edit and share");
  cmd->add_option("--shoot-threshold", o->shoot_threshold, "Shoot when S >= this (default 0.6)");
  cmd->add_option("--d-unit", o->d_unit, "Metres per unit of d (default 1)");
  cmd->add_option("--press-radius", o->press_radius, "Press radius of the xi rule in m (default 2)");
  cmd->add_option("--trust-threshold", o->trust_threshold,
                  "Trust a teammate when Believe >= this (default 1/2500)");
  cmd->add_option("--formation-l", o->formation_l, "Formation of the left side: 4-4-2 or 4-3-3");
  cmd->add_option("--formation-r", o->formation_r, "Formation of the right side: 4-4-2 or 4-3-3");
  cmd->callback([&run, o] { run = [o] { return run_decide(*o, std::cout, std::cerr); }; });
}

}  // namespace fieldlens::cli
