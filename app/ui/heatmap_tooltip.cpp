// The heatmap's hover readout: the model evaluated at the exact field point under the cursor
// (heatmap_readout), so it shows what the texel approximates, with the inputs behind it.
#include <cmath>
#include <numbers>

#include "imgui.h"

#include "app/render/heatmap_inputs.h"
#include "app/ui/panels.h"

namespace fieldlens::ui {

void heatmap_tooltip(const render::HeatmapInputs& inputs, const view::FieldTransform& transform,
                     const view::Viewport& field_viewport, bool dragging) {
  const auto hovered = hovered_pitch_point(transform, field_viewport, dragging, inputs.pitch_length, inputs.pitch_width);
  if (!hovered) return;
  const model::Vec2 p = *hovered;
  const render::HeatmapReadout r = render::heatmap_readout(inputs, p);
  ImGui::BeginTooltip();
  ImGui::Text("(%.2f, %.2f)", p.x(), p.y());
  if (inputs.defensive) {
    ImGui::Text("D %.3g  (%c's own goal)", r.value, model::side_char(inputs.shooter.side));
  } else if (inputs.xg) {
    ImGui::Text("xG %.3g  (%c%d, fitted)", r.value, model::side_char(inputs.shooter.side), inputs.shooter.unum);
  } else {
    ImGui::Text("S %.3g  (%c%d)", r.value, model::side_char(inputs.shooter.side), inputs.shooter.unum);
  }
  ImGui::Text("d %.2f  alpha %.2f deg", r.d, r.alpha * 180.0 / std::numbers::pi);
  if (!inputs.defensive) ImGui::Text("xi %d (%d in the triangle + %d pressing)", r.xi(), r.in_triangle, r.pressing);
  if (inputs.xg) ImGui::Text("open angle %.2f deg (goalie's reach off)", r.open_angle * 180.0 / std::numbers::pi);
  ImGui::EndTooltip();
}

}  // namespace fieldlens::ui
