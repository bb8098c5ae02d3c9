// The field point under the cursor for the pitch's hover readouts (heatmap, pitch control).
#include <cmath>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {

std::optional<model::Vec2> hovered_pitch_point(const view::FieldTransform& transform,
                                               const view::Viewport& field_viewport, bool dragging,
                                               double pitch_length, double pitch_width) {
  const ImGuiIO& io = ImGui::GetIO();
  const model::Vec2 mouse{io.MousePos.x, io.MousePos.y};
  if (dragging || io.WantCaptureMouse || !field_viewport.contains(mouse)) return std::nullopt;
  const model::Vec2 p = transform.to_field(mouse);
  if (std::abs(p.x()) > pitch_length / 2 || std::abs(p.y()) > pitch_width / 2) return std::nullopt;
  return p;
}

}  // namespace fieldlens::ui
