// The dominance / pitch-control hover readout: the model at the exact field point under the
// cursor (pitch_control_readout), so it shows what the texel approximates.
#include <cmath>

#include "imgui.h"

#include "app/render/pitch_control_inputs.h"
#include "app/ui/panels.h"

namespace fieldlens::ui {

void pitch_control_tooltip(const render::PitchControlInputs& inputs, const view::FieldTransform& transform,
                           const view::Viewport& field_viewport, bool dragging) {
  const auto hovered = hovered_pitch_point(transform, field_viewport, dragging, inputs.pitch_length, inputs.pitch_width);
  if (!hovered) return;
  const model::Vec2 p = *hovered;
  const render::PitchControlReadout r = render::pitch_control_readout(inputs, p);
  ImGui::BeginTooltip();
  ImGui::Text("(%.2f, %.2f)", p.x(), p.y());
  if (inputs.field == render::ControlField::PitchControl)
    ImGui::Text("P(%c controls) %.3f", model::side_char(inputs.attacking), r.value);
  if (r.first) {
    const model::Side other = model::opponent(r.first->side);
    ImGui::Text("first: %c%d, %.1f cycles before %c", model::side_char(r.first->side), r.first->unum,
                std::abs(r.arrival.margin()), model::side_char(other));
  }
  ImGui::Text("l there in %.1f, r in %.1f cycles", r.arrival.left, r.arrival.right);
  ImGui::EndTooltip();
}

}  // namespace fieldlens::ui
