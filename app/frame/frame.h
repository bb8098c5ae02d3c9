#pragma once
// The whole picture, for the GLFW window and the headless EGL context alike: the field
// (render::FieldRenderer) with the ImGui panels around it (app/ui), and the frame's input
// between them: the shortcut keys (app/view/shortcuts.h), the mouse over the field
// (field_mouse.h) and the world shown (shown_world.h). Call draw() between ImGui::NewFrame()
// and ImGui::Render(), the field's draw_background() after ImGui::Render().
#include <array>
#include <string>

#include "app/frame/field_mouse.h"
#include "app/frame/shown_world.h"
#include "app/frame/trail_cache.h"
#include "app/render/field_renderer.h"
#include "app/ui/panels.h"
#include "app/view/frame_status.h"
#include "app/view/show_source.h"
#include "app/view/view_state.h"

namespace fieldlens::frame {

class Frame {
 public:
  view::UiRequests draw(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status);

  render::FieldRenderer& field() { return field_; }
  const render::FieldRenderer& field() const { return field_; }
  // The field's viewport of the last frame (below the menu, above the timeline, left of the
  // side panel).
  const view::Viewport& field_viewport() const { return field_viewport_; }
  // The world drawn last, what-if edits applied (empty world when the source was empty).
  const model::WorldState& world() const { return shown_.world(); }
  // The show at the current index as the source has it (no edits).
  const model::WorldState& recorded_world() const { return shown_.recorded(); }
  // True when the last draw changed what the next frame shows (index, camera, overlays ...).
  bool view_changed() const { return view_changed_; }
  // Where the timeline's scrubber was drawn last (zero size without UI): x, y, width, height.
  const std::array<float, 4>& scrubber_rect() const { return scrubber_rect_; }
  // Where the decision strip was drawn last (zero size when none): x, y, width, height.
  const std::array<float, 4>& decision_strip_rect() const { return decision_strip_rect_; }
  // Where the side panel was drawn last (zero width when hidden): x, y, width, height.
  const std::array<float, 4>& side_panel_rect() const { return side_panel_rect_; }

  // The field renderer's, for the hosts and tests that reach them through the frame.
  const render::HeatmapRenderer* heatmap() const { return field_.heatmap(); }
  const render::HeatmapContours* contours() const { return field_.contours(); }
  const std::optional<render::HeatmapInputs>& last_heatmap_inputs() const { return field_.last_heatmap_inputs(); }
  const render::FieldBackground& background() const { return field_.background(); }
  void draw_background(int framebuffer_width, int framebuffer_height, float scale = 1.0f) {
    field_.draw_background(framebuffer_width, framebuffer_height, scale);
  }
  void use_static_field_cache(bool on) { field_.use_static_field_cache(on); }
  void use_cpu_control_field(bool on) { field_.use_cpu_control_field(on); }
  const render::StaticFieldCache* static_field() const { return field_.static_field(); }
  int cached_layers_drawn() const { return field_.cached_layers_drawn(); }

 private:
  void lay_out(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests);
  void handle_input(view::ViewState& view, const view::ShowSource& source, view::UiRequests& requests,
                    const model::FieldGeometry& field, bool live);
  void draw_panels(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status,
                   const model::FieldGeometry& field, const model::PlayerTypes& types, view::UiRequests& requests);

  render::FieldRenderer field_;
  ShownWorld shown_;
  TrailCache trails_;
  FieldMouse mouse_;
  view::Viewport field_viewport_;
  bool view_changed_ = false;
  std::array<float, 4> scrubber_rect_{};
  std::array<float, 4> decision_strip_rect_{};
  std::array<float, 4> side_panel_rect_{};
  std::string open_path_buffer_;
  ui::OpenBrowsers open_browsers_;
  std::string scene_path_buffer_ = "fieldlens-scene.json";
};

}  // namespace fieldlens::frame
