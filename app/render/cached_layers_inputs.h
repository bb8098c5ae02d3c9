#pragma once
// Everything the layers under the players (pitch lines, heatmap legend and contours, zones,
// arcs, gradient, trust) read when they draw. Paused, the static field cache holds their list;
// when these inputs are the same as the last frame's, so would the list be, and the frame
// keeps it instead of tessellating it again (FieldRenderer::draw_layers).
#include <array>
#include <optional>

#include "imgui.h"

#include "app/render/heatmap_inputs.h"
#include "app/view/view_state.h"
#include "model/field_geometry.h"
#include "model/formation.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::render {

struct CachedLayersInputs {
  model::WorldState world;
  model::FieldGeometry field;
  model::PlayerTypes types;
  view::FieldCamera camera;
  model::Vec2 viewport_origin = model::Vec2::Zero(), viewport_size = model::Vec2::Zero();
  std::optional<model::PlayerRef> selected;
  view::OverlaySet overlays;
  view::OverlayOptions overlay_options;
  model::ModelParams params;  // with the view's d_unit
  std::optional<view::FormationPair> formations;  // formations_for(view), none without
  std::optional<HeatmapInputs> heatmap;
  // ImGui's side: the list's anti-aliasing flags, font texture and full-screen clip rectangle.
  ImDrawListFlags draw_flags = 0;
  ImTextureID font = nullptr;
  float display_width = 0, display_height = 0;
};

bool operator==(const CachedLayersInputs& a, const CachedLayersInputs& b);

}  // namespace fieldlens::render
