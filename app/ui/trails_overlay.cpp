// The trails overlay: the ball's and the selected player's recent path as a line that fades
// out toward its oldest end.
#include <algorithm>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {
namespace {

void fading_line(ImDrawList& draw, const std::vector<model::Vec2>& points, const view::FieldTransform& t,
                 ImU32 rgb, float width) {
  if (points.size() < 2) return;
  const float n = static_cast<float>(points.size() - 1);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const model::Vec2 a = t.to_screen(points[i - 1]), b = t.to_screen(points[i]);
    const float alpha = 0.15f + 0.85f * static_cast<float>(i) / n;  // the newest segment opaque
    const ImU32 colour = (rgb & 0x00FFFFFFu) | (static_cast<ImU32>(alpha * 255.0f) << IM_COL32_A_SHIFT);
    draw.AddLine(ImVec2(static_cast<float>(a.x()), static_cast<float>(a.y())),
                 ImVec2(static_cast<float>(b.x()), static_cast<float>(b.y())), colour, width);
  }
}

}  // namespace

void trails_overlay(const view::Trails& trails, const view::FieldTransform& transform, const view::Viewport& viewport) {
  ImDrawList& draw = *ImGui::GetBackgroundDrawList();
  draw.PushClipRect(ImVec2(static_cast<float>(viewport.origin.x()), static_cast<float>(viewport.origin.y())),
                    ImVec2(static_cast<float>(viewport.origin.x() + viewport.size.x()),
                           static_cast<float>(viewport.origin.y() + viewport.size.y())),
                    true);
  fading_line(draw, trails.player, transform, IM_COL32(255, 120, 220, 255), 2.5f);
  fading_line(draw, trails.ball, transform, IM_COL32(255, 255, 255, 255), 2.0f);
  draw.PopClipRect();
}

}  // namespace fieldlens::ui
