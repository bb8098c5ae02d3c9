// The measuring tool's line over the pitch, with its readout beside the end point.
#include <algorithm>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {

void measure_overlay(const view::MeasureLine& line, const std::vector<std::string>& text,
                     const view::FieldTransform& transform, const view::Viewport& viewport) {
  ImDrawList& draw = *ImGui::GetBackgroundDrawList();
  const model::Vec2 a = transform.to_screen(line.from), b = transform.to_screen(line.to);
  const ImVec2 pa(static_cast<float>(a.x()), static_cast<float>(a.y()));
  const ImVec2 pb(static_cast<float>(b.x()), static_cast<float>(b.y()));
  const ImU32 colour = IM_COL32(255, 235, 90, 255);
  draw.PushClipRect(ImVec2(static_cast<float>(viewport.origin.x()), static_cast<float>(viewport.origin.y())),
                    ImVec2(static_cast<float>(viewport.origin.x() + viewport.size.x()),
                           static_cast<float>(viewport.origin.y() + viewport.size.y())),
                    true);
  draw.AddLine(pa, pb, colour, 2.0f);
  draw.AddCircle(pa, 4.0f, colour, 12, 2.0f);
  draw.AddCircleFilled(pb, 3.5f, colour, 12);
  // The readout right of the end point, kept inside the field's viewport.
  float width = 0, height = 0;
  for (const std::string& s : text) {
    const ImVec2 size = ImGui::CalcTextSize(s.c_str());
    width = std::max(width, size.x);
    height += size.y;
  }
  const float pad = 4.0f;
  const float left = static_cast<float>(viewport.origin.x()), top = static_cast<float>(viewport.origin.y());
  const float right = static_cast<float>(viewport.origin.x() + viewport.size.x());
  const float bottom = static_cast<float>(viewport.origin.y() + viewport.size.y());
  // Beyond the end point, away from the line: right of it for a line drawn rightwards, above it
  // for one drawn upwards; the other side where that does not fit.
  const float w = width + 2 * pad, h = height + 2 * pad;
  const bool go_right = pb.x >= pa.x ? pb.x + 12.0f + w <= right : pb.x - 12.0f - w < left;
  const bool go_down = pb.y >= pa.y ? pb.y + 8.0f + h <= bottom : pb.y - 8.0f - h < top;
  ImVec2 at(go_right ? pb.x + 12.0f : pb.x - 12.0f - w, go_down ? pb.y + 8.0f : pb.y - 8.0f - h);
  at.x = std::max(left, std::min(at.x, right - w));
  at.y = std::max(top, std::min(at.y, bottom - h));
  draw.AddRectFilled(at, ImVec2(at.x + w, at.y + h), IM_COL32(0, 0, 0, 190), 3.0f);
  float y = at.y + pad;
  for (const std::string& s : text) {
    draw.AddText(ImVec2(at.x + pad, y), IM_COL32(255, 255, 255, 255), s.c_str());
    y += ImGui::CalcTextSize(s.c_str()).y;
  }
  draw.PopClipRect();
}

}  // namespace fieldlens::ui
