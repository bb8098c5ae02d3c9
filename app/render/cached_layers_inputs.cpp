#include "app/render/cached_layers_inputs.h"

namespace fieldlens::render {
namespace {

bool same_formation(const model::Formation& a, const model::Formation& b) {
  if (a.name != b.name || a.columns != b.columns || a.rows != b.rows) return false;
  for (std::size_t i = 0; i < a.roles.size(); ++i) {
    const model::FormationRole &p = a.roles[i], &q = b.roles[i];
    if (p.unum != q.unum || p.role != q.role || !(p.zone == q.zone) || p.home != q.home) return false;
  }
  return true;
}

}  // namespace

bool operator==(const CachedLayersInputs& a, const CachedLayersInputs& b) {
  if (a.formations.has_value() != b.formations.has_value()) return false;
  if (a.formations && (!same_formation((*a.formations)[0], (*b.formations)[0]) ||
                       !same_formation((*a.formations)[1], (*b.formations)[1])))
    return false;
  return a.world == b.world && a.field == b.field && a.types == b.types && a.camera == b.camera &&
         a.viewport_origin == b.viewport_origin && a.viewport_size == b.viewport_size && a.selected == b.selected &&
         a.overlays == b.overlays && a.overlay_options == b.overlay_options && a.params == b.params &&
         a.heatmap == b.heatmap && a.draw_flags == b.draw_flags && a.font == b.font &&
         a.display_width == b.display_width && a.display_height == b.display_height;
}

}  // namespace fieldlens::render
