#include "app/frame/frame.h"

#include <algorithm>
#include <cstdint>

#include "imgui.h"

#include "app/frame/shortcut_keys.h"
#include "app/ui/panels.h"
#include "app/view/picking.h"

namespace fieldlens::frame {

view::UiRequests Frame::draw(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status) {
  const view::DrawnView before = view;
  const std::uint64_t what_if_before = view.what_if.revision();
  view::UiRequests requests;
  const model::FieldGeometry field = source.geometry();
  const model::PlayerTypes types = source.player_types();
  const std::size_t size = source.size();
  if (status.live && view.follow_live && size > 0) view.current = size - 1;
  if (size > 0) view.current = std::min(view.current, size - 1);

  lay_out(view, status, requests);
  handle_input(view, source, requests, field, status.live);
  // Before anything reads the parameters, so an edit shows in the frame that made it.
  const auto& [x, y, w, h] = side_panel_rect_;
  if (view.show_ui) ui::side_panel(view, {x, y, w, h}, shown_.world(), field, types, status, requests, source);
  field_.draw({shown_.world(), shown_.recorded(), field, types, view, field_viewport_, status.live_status, size > 0,
               status.agent});
  draw_panels(view, source, status, field, types, requests);

  view_changed_ = !(static_cast<const view::DrawnView&>(view) == before) || view.what_if.revision() != what_if_before;
  return requests;
}

// The menu bar on top, the timeline (and the decision strip) at the bottom, the side panel
// docked right between them, the field in what is left: no panel covers it.
void Frame::lay_out(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests) {
  const ImGuiIO& io = ImGui::GetIO();
  float top = 0, bottom = 0;
  if (view.show_ui) top = ui::main_menu(view, status, requests, open_path_buffer_, scene_path_buffer_, open_browsers_);
  const bool strip = view.show_ui && view.show_decision_strip && status.decisions;
  if (view.show_ui) bottom = ui::kTimelineHeight + (strip ? ui::kDecisionStripHeight : 0.0f);
  const float height = std::max(1.0f, io.DisplaySize.y - top - bottom);
  const float side = ui::side_panel_width(view, io.DisplaySize.x);
  side_panel_rect_ = {io.DisplaySize.x - side, top, side, height};
  field_viewport_ = view::Viewport{{0.0, top}, {std::max(1.0f, io.DisplaySize.x - side), height}};
}

void Frame::handle_input(view::ViewState& view, const view::ShowSource& source, view::UiRequests& requests,
                         const model::FieldGeometry& field, bool live) {
  view::ShortcutContext keys{view, source, requests, field_viewport_, shown_.world(), live};
  handle_shortcut_keys(keys);
  shown_.fetch(source, view.current);
  shown_.apply_what_if(view);
  mouse_.handle(view, field, field_viewport_, shown_.world());
  shown_.apply_what_if(view);  // this frame's drag reaches the heatmap, overlays and panels now
  if (view.auto_select) view.selected = view::nearest_to_ball(shown_.world(), view.auto_select_side);
}

void Frame::draw_panels(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status,
                        const model::FieldGeometry& field, const model::PlayerTypes& types,
                        view::UiRequests& requests) {
  scrubber_rect_ = {};
  decision_strip_rect_ = {};
  if (view.show_ui) {
    const auto marks = source.marks();
    const ui::ScrubberRect r = ui::timeline_panel(view, source, marks, status);
    scrubber_rect_ = {r.x, r.y, r.width, r.height};
    decision_strip_rect_ = {r.strip.x, r.strip.y, r.strip.width, r.strip.height};
    if (view.show_player_types) ui::player_types_panel(view, types);
    if (view.show_help) ui::help_panel(view);
    if (const auto& heatmap = field_.last_heatmap_inputs()) {
      const view::FieldTransform transform(field_viewport_, field, view.camera);
      ui::heatmap_tooltip(*heatmap, transform, field_viewport_, view.what_if.dragging().has_value());
    }
    if (const auto& control = field_.last_pitch_control_inputs()) {
      const view::FieldTransform transform(field_viewport_, field, view.camera);
      ui::pitch_control_tooltip(*control, transform, field_viewport_, view.what_if.dragging().has_value());
    }
  }
  ui::field_menu(view, shown_.world(), mouse_.menu_target(), status.live ? &requests : nullptr);
  if (view.overlays[view::Overlay::Trails])
    ui::trails_overlay(trails_.get(source, view), view::FieldTransform(field_viewport_, field, view.camera),
                       field_viewport_);
  if (view.measure) {
    const view::MeasureReadout r =
        view::measure(*view.measure, source.motion_params(), shown_.world(), types, view.selected);
    ui::measure_overlay(*view.measure, view::measure_text(r), view::FieldTransform(field_viewport_, field, view.camera),
                        field_viewport_);
  }
}

}  // namespace fieldlens::frame
