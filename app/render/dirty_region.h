#pragma once
// Which pixels of the frame changed since the last one, from ImGui's draw data alone: the
// window keeps its back buffer and redraws and presents only those rectangles.
// A pixel can only look different when a triangle covering it, old or new, differs (position,
// uv, colour, order, clip rectangle or texture), so the damage is the boxes of the triangles
// that differ; anything the draw data does not describe (the framebuffer size, the field's
// background rectangle, other textures than the font atlas, callbacks) asks for a full redraw.
// Pure logic: no GL.
#include <cstddef>
#include <optional>
#include <vector>

#include "imgui.h"

#include "app/render/field_layers.h"

namespace fieldlens::render {

PixelRect bounding(const PixelRect& a, const PixelRect& b);
PixelRect intersection(const PixelRect& a, const PixelRect& b);

// The pixels ImGui's OpenGL3 backend lets a command draw (its glScissor box), top-left origin.
PixelRect scissor_box(const ImVec4& clip_rect, int framebuffer_height);

// One frame's draw data, copied (the host keeps the last one to compare with the next).
struct DrawCommandCopy {
  ImVec4 clip_rect;
  ImTextureID texture = nullptr;
  unsigned vtx_offset = 0, idx_offset = 0, elem_count = 0;
  bool callback = false;
};
struct DrawListCopy {
  std::vector<ImDrawVert> vertices;
  std::vector<ImDrawIdx> indices;
  std::vector<DrawCommandCopy> commands;
};
struct FrameSnapshot {
  bool valid = false;
  int width = 0, height = 0;  // framebuffer pixels
  ImVec2 display_pos{0, 0}, scale{1, 1};
  FieldBackground background;
  std::vector<DrawListCopy> lists;
};
// Copies `data` into `out`, reusing its buffers.
void take_snapshot(const ImDrawData& data, const FieldBackground& background, int framebuffer_width,
                   int framebuffer_height, FrameSnapshot& out);

// The rectangles to redraw to turn `before`'s picture into `after`'s (empty: nothing changed),
// at most `max_rects` of them, or none at all when only a full redraw is safe. `font` is the
// one texture whose content is known not to change between frames. 16: with llvmpipe on one
// thread the pixels cost more than the triangles drawn again in a second rectangle (playing
// at 1x: 8 rectangles 86 k pixels, 16 rectangles 43 k; 94444cc:BENCHMARKS.md "App: window CPU").
std::optional<std::vector<PixelRect>> damage_between(const FrameSnapshot& before, const FrameSnapshot& after,
                                                     ImTextureID font, std::size_t max_rects = 16);

// Joins rectangles that overlap, then the pairs whose union adds the least area, until at most
// `max_rects` are left; the result never overlaps (the partial redraw clears every rectangle
// before it draws into any).
std::vector<PixelRect> merge_rects(std::vector<PixelRect> rects, std::size_t max_rects);

}  // namespace fieldlens::render
