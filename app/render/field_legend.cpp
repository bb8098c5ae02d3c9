#include "app/render/field_legend.h"

#include "app/render/field_layers.h"
#include "app/render/heatmap_contours.h"

namespace fieldlens::render {

void draw_field_legend(ImDrawList& draw, const view::Viewport& vp, const char* title,
                       const std::function<ImU32(double)>& colour_at, int ticks,
                       const std::function<std::string(int)>& tick_text) {
  const float x1 = static_cast<float>(vp.origin.x() + vp.size.x()) - 46.0f;
  const float y0 = static_cast<float>(vp.origin.y() + vp.size.y()) - 190.0f;
  const float h = 150.0f, w = 12.0f;
  const ImU32 white = IM_COL32(255, 255, 255, 255);
  draw.AddRectFilled(ImVec2(x1 - 40, y0 - 22), ImVec2(x1 + w + 40, y0 + h + 8), IM_COL32(0, 0, 0, 150), 4.0f);
  const int steps = 50;
  for (int i = 0; i < steps; ++i) {
    const float ya = y0 + h * i / steps, yb = y0 + h * (i + 1) / steps;
    draw.AddRectFilled(ImVec2(x1, ya), ImVec2(x1 + w, yb + 0.5f), colour_at(1.0 - (i + 0.5) / steps));
  }
  draw.AddText(ImVec2(x1 - 30, y0 - 18), white, title);
  for (int k = 0; k <= ticks; ++k) {
    const float y = y0 + h * k / ticks;
    draw.AddLine(ImVec2(x1 - 3, y), ImVec2(x1, y), white);
    draw.AddText(ImVec2(x1 + w + 4, y - 7), white, tick_text(k).c_str());
  }
}

void draw_thinned_paths(ImDrawList& draw, const view::FieldTransform& transform, const std::vector<ContourPath>& paths,
                        ImU32 colour, float width) {
  std::vector<ImVec2> points;
  for (const ContourPath& path : paths) {
    ContourPath on_screen{{}, path.closed};
    on_screen.points.reserve(path.points.size());
    for (const model::Vec2& p : path.points) on_screen.points.push_back(transform.to_screen(p));
    const ContourPath thin = simplify_contour_path(on_screen, kContourThinningPlayingPx);
    points.clear();
    for (const model::Vec2& p : thin.points) points.push_back(to_im(p));
    draw.AddPolyline(points.data(), static_cast<int>(points.size()), colour,
                     thin.closed ? ImDrawFlags_Closed : ImDrawFlags_None, width);
  }
}

}  // namespace fieldlens::render
