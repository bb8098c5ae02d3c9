#include "app/render/heatmap_changes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>
#include <utility>

namespace fieldlens::render {

std::vector<TexelRect> changed_texel_blocks(const std::vector<float>& before, const std::vector<float>& after,
                                            int width, int height, int block) {
  std::vector<TexelRect> out;
  const auto size = static_cast<std::size_t>(std::max(0, width)) * static_cast<std::size_t>(std::max(0, height));
  if (before.size() < size || after.size() < size || block <= 0) return {{0, 0, width, height}};
  for (int y0 = 0; y0 < height; y0 += block) {
    const int y1 = std::min(height, y0 + block);
    TexelRect run{};
    for (int x0 = 0; x0 < width; x0 += block) {
      const int x1 = std::min(width, x0 + block);
      bool changed = false;
      for (int y = y0; y < y1 && !changed; ++y) {
        const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x0);
        changed = std::memcmp(&before[at], &after[at], static_cast<std::size_t>(x1 - x0) * sizeof(float)) != 0;
      }
      if (changed && run.x1 == x0 && run.x1 > run.x0) {
        run.x1 = x1;
      } else if (changed) {
        if (run.x1 > run.x0) out.push_back(run);
        run = {x0, y0, x1, y1};
      }
    }
    if (run.x1 > run.x0) out.push_back(run);
  }
  return out;
}

PixelRect texels_on_screen(const FieldBackground& bg, const TexelRect& t) {
  const ScreenRect& pitch = bg.heatmap_pitch;
  const float w = std::max(1.0f, pitch.x1 - pitch.x0), h = std::max(1.0f, pitch.y1 - pitch.y0);
  const float columns = static_cast<float>(std::max(1, bg.heatmap_width));
  const float rows = static_cast<float>(std::max(1, bg.heatmap_height));
  // Texture coordinates as HeatmapRenderer::draw_over_pitch maps them: u along the screen's
  // x, v down the screen's rows, both turned round when the camera is swapped.
  float u0 = static_cast<float>(t.x0 - 1) / columns, u1 = static_cast<float>(t.x1 + 1) / columns;
  float v0 = static_cast<float>(t.y0 - 1) / rows, v1 = static_cast<float>(t.y1 + 1) / rows;
  if (bg.heatmap_swapped) {
    std::tie(u0, u1) = std::pair{1 - u1, 1 - u0};
    std::tie(v0, v1) = std::pair{1 - v1, 1 - v0};
  }
  const PixelRect r{static_cast<int>(std::floor(pitch.x0 + u0 * w)) - 1, static_cast<int>(std::floor(pitch.y0 + v0 * h)) - 1,
                    static_cast<int>(std::ceil(pitch.x0 + u1 * w)) + 1, static_cast<int>(std::ceil(pitch.y0 + v1 * h)) + 1};
  const auto [x0, y0, x1, y1] = pitch_pixels(bg);
  const PixelRect drawn{x0, y0, x1, y1};
  const PixelRect cut{std::max(r.x0, drawn.x0), std::max(r.y0, drawn.y0), std::min(r.x1, drawn.x1), std::min(r.y1, drawn.y1)};
  return cut.empty() ? PixelRect{} : cut;
}

}  // namespace fieldlens::render
