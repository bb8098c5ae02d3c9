#pragma once
// Everything the user changes about HOW the game is shown; never the game itself.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "app/view/field_transform.h"
#include "app/view/measure_tool.h"
#include "app/view/overlay_options.h"
#include "app/view/what_if_editor.h"
#include "model/formation.h"
#include "model/model_params.h"
#include "model/player.h"
#include "model/xg_model.h"

namespace fieldlens::view {

// The overlays' names as the CLI and the View menu spell them, in drawing order.
// agent / belief: what the selected agent drew and believed (its librcsc debug data, when opened).
enum class Overlay : int { Heatmap, Arcs, Gradient, Decisions, Zones, Trust, Trails, Dominance, PitchControl, Agent, Belief, Count };
inline constexpr std::array<std::string_view, static_cast<int>(Overlay::Count)> kOverlayNames = {
    "heatmap", "arcs", "gradient", "decisions", "zones", "trust", "trails", "dominance", "pitch_control", "agent", "belief"};
// The overlays F2 .. F7 toggle (F9 is the side panel): the first six; the later ones have letters.
inline constexpr std::size_t kOverlayFunctionKeys = 6;
std::optional<Overlay> overlay_from_name(std::string_view name);
bool overlay_implemented(Overlay overlay);

struct OverlaySet {
  std::array<bool, static_cast<int>(Overlay::Count)> on{};
  bool operator[](Overlay o) const { return on[static_cast<int>(o)]; }
  void set(Overlay o, bool value) { on[static_cast<int>(o)] = value; }
  bool operator==(const OverlaySet&) const = default;
};

// What fieldlens opens with before the user chose (the settings keep the choice): the
// analysis on, the heatmap (the ball holder's S), the arcs and the decisions; agent and belief
// (nothing until agent logs are opened).
OverlaySet opening_overlays();

inline constexpr std::array<double, 7> kSpeeds = {0.25, 0.5, 1, 2, 4, 8, 16};

// A loop over the shows [first, last] (indices of the source), set from the timeline.
struct LoopRange {
  std::size_t first = 0, last = 0;
  bool operator==(const LoopRange&) const = default;
};

// The two sides' formations (by side_index) of an opened scene or sandbox, comparable.
struct FormationPair : std::array<model::Formation, 2> {
  FormationPair() = default;
  FormationPair(std::array<model::Formation, 2> both) : std::array<model::Formation, 2>(std::move(both)) {}
  bool operator==(const FormationPair& other) const;
};

// Everything about the view that a frame draws from. The frame compares it whole (the
// defaulted ==) to know whether the next frame shows something else, so a field added here
// cannot be left out of that comparison; what a frame does not draw lives in ViewState.
struct DrawnView {
  FieldCamera camera;
  std::size_t current = 0;         // show index in the source
  bool playing = false;
  bool reverse = false;            // Shift+Space: playing backwards, at the same speeds
  std::optional<LoopRange> loop;   // playing wraps inside it
  bool live_frozen = false;        // live: Space at the live edge froze the view (recording goes on)
  int speed_step = 2;              // index into kSpeeds: 1x
  bool follow_live = true;         // live: stay on the newest show until the user scrubs back
  std::optional<model::PlayerRef> selected;
  bool auto_select = false;        // A: keep selecting the player nearest the ball
  std::optional<model::Side> auto_select_side;  // L / R: only that team's players (A: either)
  OverlaySet overlays;
  bool show_ui = true;             // menus, panels, timeline
  bool show_stamina = false;
  bool show_view_cones = false;    // V
  bool show_offside_lines = false; // O
  bool show_inspector = true;      // the side panel's sections (app/ui/side_panel.cpp)
  bool show_side_panel = true;     // F9: the panel docked right of the pitch
  double side_panel_width = 320;   // pixels; dragged at its left edge, clamped where drawn
  bool show_decision_strip = true;  // under the scrubber, when the host computes the series
  bool show_player_types = false;
  bool show_help = false;
  bool show_open_dialog = false;
  bool show_open_scene_dialog = false;
  bool show_save_scene_dialog = false;
  bool show_open_agent_dialog = false;  // File > Open agent logs (a folder)
  // The formations of an opened scene or sandbox; none: the default for both.
  std::optional<FormationPair> formations;
  OverlayOptions overlay_options;  // heatmap field, scale, opacity, contours, arrow spacing
  model::ModelParams params;       // every overlay's model parameters (d_unit: metres per unit of d)
  std::optional<model::XgModel> xg_model;  // the xG field's model (--xg-model); none: the bundled one
  bool show_model_panel = false;   // the side panel's "Model parameters" section
  std::optional<MeasureLine> measure;  // Shift+right drag; shown until the next click on the pitch
  bool show_analysis_panel = false;  // the side panel's "Analysis" section (shots, S against goals)
  bool analysis_shows_folder = true;  // it shows File > Analyse folder's logs when there are some
  bool show_analyse_folder_dialog = false;
  // The agents' debug data (app/view/agent_mind.h): the Agent panel's section, its level check
  // boxes (librcsc's bits) and the agent layer's "every player" toggle.
  bool show_agent_panel = true;
  std::uint32_t agent_levels = 0xffffffffu;
  bool agent_every_player = false;
  int belief_object = 0;           // the belief-error strip's object (app/view/belief_errors.h)

  bool operator==(const DrawnView&) const = default;
};

struct ViewState : DrawnView {
  double play_accumulator = 0;     // fractional shows not yet advanced
  WhatIfEditor what_if;            // edits shown over the current show, never in the timeline (its revision() says when they change)
  // The Agent panel's find box: its text, whether it searches every player's log, and the
  // last search's outcome ("no match after cycle 120").
  std::string agent_search;
  bool agent_search_every = false;
  std::string agent_search_note;

  double speed() const { return kSpeeds[static_cast<std::size_t>(speed_step)]; }
};

// The parameters the overlays, panels and decisions use.
model::ModelParams model_params(const ViewState& view);

}  // namespace fieldlens::view
