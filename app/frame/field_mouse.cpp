#include "app/frame/field_mouse.h"

#include <algorithm>
#include <cmath>

#include "imgui.h"

#include "app/view/picking.h"

namespace fieldlens::frame {
namespace {

model::Vec2 to_vec(ImVec2 v) { return {v.x, v.y}; }

}  // namespace

// Shift+right drag draws the measuring line (instead of panning); the line stays until the
// next click on the pitch. True while the gesture has the mouse.
bool FieldMouse::measure(view::ViewState& view, const view::FieldTransform& t, const model::Vec2& mouse,
                         bool over_field) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool any_click = ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                         ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
  if (over_field && any_click) view.measure.reset();
  if (over_field && io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    measuring_ = true;
    view.measure = view::MeasureLine{t.to_field(mouse), t.to_field(mouse)};
  }
  if (!measuring_) return false;
  if (!io.MouseDown[ImGuiMouseButton_Right]) measuring_ = false;
  else if (view.measure) view.measure->to = t.to_field(mouse);
  return true;
}

void FieldMouse::handle(view::ViewState& view, const model::FieldGeometry& field, const view::Viewport& viewport,
                        const model::WorldState& world) {
  const ImGuiIO& io = ImGui::GetIO();
  const model::Vec2 mouse = to_vec(io.MousePos);
  const bool over_field = viewport.contains(mouse) && !io.WantCaptureMouse;
  const view::FieldTransform t(viewport, field, view.camera);
  view::WhatIfEditor& edit = view.what_if;
  // The wheel turns a dragged player's body (15 degrees a notch) instead of zooming.
  if (edit.dragging() && io.MouseWheel != 0.0f) edit.rotate(15.0 * io.MouseWheel);
  else if (over_field && io.MouseWheel != 0.0f)
    view.camera = view::zoom_about(view.camera, viewport, field, mouse, std::pow(1.15, io.MouseWheel));
  if (measure(view, t, mouse, over_field)) return;
  if (over_field && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ImGui::IsMouseClicked(ImGuiMouseButton_Middle)))
    dragging_field_ = true;
  if (!io.MouseDown[ImGuiMouseButton_Right] && !io.MouseDown[ImGuiMouseButton_Middle]) dragging_field_ = false;
  // A right click that did not pan opens the field menu (add / remove players) there.
  if (over_field && ImGui::IsMouseReleased(ImGuiMouseButton_Right) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Right] < 16.0f) {
    field_menu_at_ = t.to_field(mouse);
    field_menu_player_ = view::pick_player(world, t, mouse, std::max(12.0, t.to_screen_length(1.5)));
    ImGui::OpenPopup(ui::kFieldMenuId);
  }
  if (dragging_field_ && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
    view.camera = view::pan(view.camera, viewport, field, to_vec(io.MouseDelta));
  // Left button: a click selects the player under it (grass: unselects); a drag moves the
  // grabbed player or ball in the what-if layer and keeps the selection, so a defender can be
  // moved while the selected shooter's heatmap and decision follow. Release ends the gesture.
  if (over_field && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const double reach = std::max(12.0, t.to_screen_length(1.5));
    const double ball_reach = std::max(7.0, t.to_screen_length(0.6));
    const auto object = view::pick_object(world, t, mouse, ball_reach, reach);
    view.auto_select = false;
    press_moved_ = false;
    if (object) edit.begin_drag(*object, t.to_field(mouse), world);
    else view.selected.reset();
  }
  if (edit.dragging()) {
    if (!io.MouseDown[ImGuiMouseButton_Left]) {
      const model::ObjectRef object = *edit.dragging();
      edit.end_drag();
      if (!press_moved_ && !object.is_ball) view.selected = object.player;
    } else if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
      edit.drag_to(t.to_field(mouse));
      press_moved_ = true;
    }
  }
}

}  // namespace fieldlens::frame
