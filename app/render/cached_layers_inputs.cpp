#include "app/render/cached_layers_inputs.h"

namespace fieldlens::render {
bool operator==(const CachedLayersInputs& a, const CachedLayersInputs& b) {
  return a.formations == b.formations && a.world == b.world && a.field == b.field && a.types == b.types && a.camera == b.camera &&
         a.viewport_origin == b.viewport_origin && a.viewport_size == b.viewport_size && a.selected == b.selected &&
         a.overlays == b.overlays && a.overlay_options == b.overlay_options && a.params == b.params &&
         a.heatmap == b.heatmap && a.draw_flags == b.draw_flags && a.font == b.font &&
         a.display_width == b.display_width && a.display_height == b.display_height;
}

}  // namespace fieldlens::render
