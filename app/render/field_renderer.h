#pragma once
// The field, without any panel: the layers (app/render/field_layers.h) drawn into ImGui's
// background draw list, the heatmap's GPU pass and contours, the static field cache and the
// list of the cached layers kept while nothing they read changed. The frame
// (app/frame/frame.h) calls draw() once a frame between ImGui::NewFrame() and ImGui::Render(),
// and the host draw_background() after ImGui::Render().
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "app/render/cached_layers_inputs.h"
#include "app/render/field_layers.h"
#include "app/render/heatmap_inputs.h"
#include "app/render/pitch_control_inputs.h"
#include "app/view/field_transform.h"
#include "app/view/view_state.h"

namespace fieldlens::render {

class HeatmapRenderer;
class PitchControlRenderer;
class StaticFieldCache;
class HeatmapContours;

// What one frame of the field is drawn from.
struct FieldScene {
  const model::WorldState& world;     // shown: the view's what-if edits applied
  const model::WorldState& recorded;  // the show before the edits (ghosts)
  const model::FieldGeometry& field;
  const model::PlayerTypes& types;
  const view::ViewState& view;
  const view::Viewport& viewport;     // where the field is drawn (below the menu, above the timeline)
  std::string_view live_status;       // "connected to ..." / "" for a log
  bool has_shows = false;             // the source is not empty (no heatmap otherwise)
  const view::AgentMind* agent = nullptr;  // the agents' debug data (agent / belief layers)
};

class FieldRenderer {
 public:
  FieldRenderer();
  ~FieldRenderer();

  void draw(const FieldScene& scene);

  const HeatmapRenderer* heatmap() const { return heatmap_.get(); }
  const HeatmapContours* contours() const { return contours_.get(); }
  // The heatmap's inputs of the last frame (none when the overlay is off or nobody shoots).
  const std::optional<HeatmapInputs>& last_heatmap_inputs() const { return heatmap_inputs_; }
  // Dominance / pitch control (they take the place of the heatmap under the pitch when on).
  const PitchControlRenderer* pitch_control() const { return pitch_control_.get(); }
  const std::optional<PitchControlInputs>& last_pitch_control_inputs() const { return pitch_control_inputs_; }
  // What the host clears before drawing this frame's ImGui lists (see field_layers.h).
  const FieldBackground& background() const { return background_; }
  // After ImGui::Render(), before rendering ImGui's draw data, with the bound framebuffer's
  // size: the margin, the grass and (unless the heatmap, which lies under them, is on) the
  // pitch lines, from the static field cache.
  void draw_background(int framebuffer_width, int framebuffer_height, float scale = 1.0f);
  // On by default; the window turns it off (the blit to its back buffer is not a copy).
  void use_static_field_cache(bool on) { static_field_wanted_ = on; }
  // Pitch control's values from the CPU's grid where GL renders in software (on by default:
  // control_source_for_current_context); off keeps the fragment shader everywhere.
  void use_cpu_control_field(bool on);
  // The cache, when the last frame used it (tests).
  const StaticFieldCache* static_field() const { return pitch_cached_ ? static_field_.get() : nullptr; }
  // How many frames drew the layers the cache holds, rather than keeping the last list (tests).
  int cached_layers_drawn() const { return cached_layers_drawn_; }

 private:
  void update_heatmap(const FieldScene& scene);
  void update_pitch_control(const FieldScene& scene);  // field_renderer_pitch_control.cpp
  void compose_pitch_control(const FieldScene& scene, const view::FieldTransform& transform);
  std::optional<HeatmapInputs> xg_inputs(const FieldScene& scene) const;
  void choose_background(const FieldScene& scene, const view::FieldTransform& transform);
  void draw_layers(const FieldScene& scene, const view::FieldTransform& transform);
  CachedLayersInputs cached_layers_inputs(const FieldScene& scene, const ImDrawList& draw) const;

  std::vector<std::unique_ptr<FieldLayer>> layers_;
  std::unique_ptr<HeatmapRenderer> heatmap_;
  std::unique_ptr<HeatmapContours> contours_;
  std::optional<HeatmapInputs> heatmap_inputs_;
  bool cpu_control_field_ = true;
  std::unique_ptr<PitchControlRenderer> pitch_control_;
  std::optional<PitchControlInputs> pitch_control_inputs_;
  FieldBackground background_;
  std::unique_ptr<ImDrawList> pitch_lines_;  // this frame's pitch lines when pitch_cached_
  std::unique_ptr<StaticFieldCache> static_field_;
  bool pitch_cached_ = false;
  std::optional<CachedLayersInputs> kept_inputs_;  // what the kept list was drawn from (paused)
  int cached_layers_drawn_ = 0;
  bool heatmap_under_cache_ = false;  // playing: the heatmap is laid under the cache's pixels
  ScreenRect heatmap_pitch_;           // the whole pitch on screen, for compose_under
  bool heatmap_swapped_ = false;
  // Without the static field cache: the heatmap drawn directly (FieldBackground::heatmap_direct),
  // its picture numbered by what it depends on (the values, the pitch on screen, the camera's turn).
  std::array<float, 6> direct_key_{};
  int direct_generation_ = 0;
  bool static_field_wanted_ = true;
};

}  // namespace fieldlens::render
