#pragma once
// What the two field overlays (heatmap, dominance / pitch control) draw alike over the pitch:
// the legend bar at the viewport's bottom right (one field shows at a time, so they share the
// place) and their level lines as thinned polylines.
#include <functional>
#include <string>
#include <vector>

#include "imgui.h"

#include "app/render/heatmap_contour_paths.h"
#include "app/view/field_transform.h"

namespace fieldlens::render {

// A dark backdrop, `title` above a colour bar coloured colour_at(t) from t = 1 at the top to 0 at
// the bottom, and ticks + 1 ticks evenly down its side, tick k (0 at the top) labelled tick_text(k).
void draw_field_legend(ImDrawList& draw, const view::Viewport& viewport, const char* title,
                       const std::function<ImU32(double)>& colour_at, int ticks,
                       const std::function<std::string(int)>& tick_text);

// Each path (field metres) thinned on screen (sub-pixel, kContourThinningPlayingPx) and drawn as
// one polyline.
void draw_thinned_paths(ImDrawList& draw, const view::FieldTransform& transform, const std::vector<ContourPath>& paths,
                        ImU32 colour, float width);

}  // namespace fieldlens::render
