#pragma once
// What-if scene files: a base world, the what-if edits over it, the model parameters, the
// formations by name and the selection, as JSON, so a scene can be shared, decided on
// (`fieldlens decide --scene`) and rendered headless (`fieldlens render --scene`).
//
//   {"fieldlens_scene": 1,
//    "source": {"kind": "log", "log": "game.rcg.gz", "cycle": 120, "sub_step": 0}
//              | {"kind": "sandbox"} | {"kind": "sample", ...},
//    "world": {"cycle", "play_mode": "play_on", "teams": [{"name", "score"}, x2],
//              "ball": {"x", "y", "vx", "vy"},
//              "players": [{"side": "l", "unum", "type", "state", "x", "y", "vx", "vy",
//                           "body", "neck", "view_width", "view_high", "stamina", ...}]},
//    "field": {...FieldGeometry...}, "player_types": [{...PlayerType...}],
//    "what_if": {"ball": {"x", "y", "vx", "vy"} (each optional),
//                "players": [{"side", "unum", "x", "y", "body"}],   (x/y and body optional)
//                "added": [player], "removed": [{"side", "unum"}]},
//    "params": {...ModelParams...}, "formations": {"l": "4-4-2", "r": "4-3-3"},
//    "selection": null | "ball" | {"side", "unum"},
//    "expect": {...}}   (free-form, kept for tests: hand-built scenes say what they show)
// Only on-pitch players are written; missing optional fields take the model's defaults.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "model/field_geometry.h"
#include "model/model_params.h"
#include "model/player_type.h"
#include "model/result.h"
#include "model/what_if.h"
#include "model/world_state.h"

namespace fieldlens::scene {

inline constexpr int kSceneVersion = 1;

struct SceneSource {
  std::string kind = "sandbox";  // "log", "sandbox" or "sample"
  std::string log_path;          // kind "log" / "sample": the log it was taken from
  int cycle = 0;
  int sub_step = 0;
  bool operator==(const SceneSource&) const = default;
};

struct Scene {
  SceneSource source;
  model::WorldState world;  // the base world, as recorded
  model::FieldGeometry field;
  model::PlayerTypes player_types;
  model::WhatIfLayer what_if;
  model::ModelParams params;
  std::string formation_l = "4-4-2";
  std::string formation_r = "4-4-2";
  std::optional<model::ObjectRef> selection;
  nlohmann::json expect;  // null unless the file has one

  // The world every view and decision shows: the base with the edits applied.
  model::WorldState edited_world() const { return what_if.apply(world); }
  bool operator==(const Scene&) const = default;
};

nlohmann::json scene_to_json(const Scene& scene);
std::string scene_to_text(const Scene& scene);  // pretty, with a final newline
// Errors name `source_name` and the JSON path: "x.json: world.players[3].x: expected a number".
model::Result<Scene> scene_from_text(std::string_view text, std::string_view source_name);

model::Result<Scene> load_scene_file(const std::string& path);
// Empty on success, else the message (names the path).
std::string save_scene_file(const Scene& scene, const std::string& path);

// The embedded default to play with: both teams at kick-off positions, no edits.
Scene sandbox_scene(const std::string& formation_l = "4-4-2",
                    const std::string& formation_r = "4-4-2");

}  // namespace fieldlens::scene
