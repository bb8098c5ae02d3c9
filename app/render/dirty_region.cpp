#include "app/render/dirty_region.h"

#include "app/render/heatmap_changes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fieldlens::render {
namespace {

// Boxes of changed triangles closer than this (pixels) grow one rectangle: an object's
// triangles are consecutive, so a moved player becomes one or two rectangles, not hundreds.
constexpr int kJoinDistance = 8;

// Bitwise, as memcmp would, but inline: this runs for every triangle of every frame.
bool same_vertex(const ImDrawVert& a, const ImDrawVert& b) {
  static_assert(sizeof(ImDrawVert) == 20, "pos, uv, col");
  std::uint64_t a0, a1, b0, b1;
  std::uint32_t a2, b2;
  std::memcpy(&a0, &a, 8), std::memcpy(&a1, reinterpret_cast<const char*>(&a) + 8, 8);
  std::memcpy(&a2, reinterpret_cast<const char*>(&a) + 16, 4);
  std::memcpy(&b0, &b, 8), std::memcpy(&b1, reinterpret_cast<const char*>(&b) + 8, 8);
  std::memcpy(&b2, reinterpret_cast<const char*>(&b) + 16, 4);
  return ((a0 ^ b0) | (a1 ^ b1) | (a2 ^ b2)) == 0;
}

// The pixels an edge between `a` and `b` can touch (anti-aliasing aside: rectangles have none).
int floor_px(float v) { return static_cast<int>(std::max(-1e6f, std::floor(v))) - 1; }
int ceil_px(float v) { return static_cast<int>(std::min(1e6f, std::ceil(v))) + 1; }

struct Triangles {  // one command's triangles in one snapshot
  const DrawListCopy& list;
  const DrawCommandCopy& command;
  const ImDrawVert& vertex(unsigned triangle, int corner) const {
    return list.vertices[command.vtx_offset + list.indices[command.idx_offset + triangle * 3 + corner]];
  }
  unsigned count() const { return command.elem_count / 3; }
  bool in_bounds() const {
    if (command.idx_offset + command.elem_count > list.indices.size()) return false;
    if (command.elem_count == 0) return true;
    const auto begin = list.indices.begin() + command.idx_offset;
    return command.vtx_offset + *std::max_element(begin, begin + command.elem_count) < list.vertices.size();
  }
  // The same index values as `other`'s command (the same shapes, vertex for vertex).
  bool same_indices(const Triangles& other) const {
    return command.elem_count == other.command.elem_count &&
           std::memcmp(&list.indices[command.idx_offset], &other.list.indices[other.command.idx_offset],
                       command.elem_count * sizeof(ImDrawIdx)) == 0;
  }
  // The indices' range [lo, hi) (after in_bounds()).
  std::pair<unsigned, unsigned> vertex_range() const {
    if (command.elem_count == 0) return {0, 0};
    const auto begin = list.indices.begin() + command.idx_offset;
    const auto [lo, hi] = std::minmax_element(begin, begin + command.elem_count);
    return {*lo, *hi + 1u};
  }
  // changed[v - lo] = 1 where vertex v (an index value) differs from `other`'s, for v in
  // [lo, hi) of both commands; runs of equal vertices are skipped by memcmp.
  void mark_changed_vertices(const Triangles& other, unsigned lo, unsigned hi, std::vector<unsigned char>& changed) const {
    constexpr unsigned kRun = 32;
    const ImDrawVert* a = &list.vertices[command.vtx_offset];
    const ImDrawVert* b = &other.list.vertices[other.command.vtx_offset];
    for (unsigned v = lo; v < hi; v += kRun) {
      const unsigned end = std::min(hi, v + kRun);
      if (std::memcmp(a + v, b + v, (end - v) * sizeof(ImDrawVert)) == 0) continue;
      for (unsigned k = v; k < end; ++k) changed[k - lo] = !same_vertex(a[k], b[k]);
    }
  }
  bool uses_changed_vertex(unsigned triangle, unsigned lo, const std::vector<unsigned char>& changed) const {
    const ImDrawIdx* i = &list.indices[command.idx_offset + triangle * 3];
    return changed[i[0] - lo] | changed[i[1] - lo] | changed[i[2] - lo];
  }
  // The pixels the triangle can touch (its anti-aliasing fringe is geometry too), clipped.
  PixelRect box(unsigned triangle, const PixelRect& clip) const {
    float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (int c = 0; c < 3; ++c) {
      const ImVec2 p = vertex(triangle, c).pos;
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    return intersection({floor_px(x0), floor_px(y0), ceil_px(x1), ceil_px(y1)}, clip);
  }
};

// Triangles `t` and `t + 1` as ImGui's PrimRect writes an axis-aligned rectangle of one colour
// and uv: corners a b c and a c d, a top-left, c bottom-right.
std::optional<std::array<float, 4>> plain_rect(const Triangles& q, unsigned t) {
  if (t + 1 >= q.count()) return std::nullopt;
  const ImDrawVert &a = q.vertex(t, 0), &b = q.vertex(t, 1), &c = q.vertex(t, 2), &d = q.vertex(t + 1, 2);
  if (!same_vertex(a, q.vertex(t + 1, 0)) || !same_vertex(c, q.vertex(t + 1, 1))) return std::nullopt;
  if (a.pos.y != b.pos.y || b.pos.x != c.pos.x || c.pos.y != d.pos.y || d.pos.x != a.pos.x) return std::nullopt;
  for (const ImDrawVert* v : {&b, &c, &d})
    if (v->col != a.col || v->uv.x != a.uv.x || v->uv.y != a.uv.y) return std::nullopt;
  return std::array<float, 4>{a.pos.x, a.pos.y, c.pos.x, c.pos.y};
}

bool same_triangle(const Triangles& a, unsigned i, const Triangles& b, unsigned j) {
  return same_vertex(a.vertex(i, 0), b.vertex(j, 0)) && same_vertex(a.vertex(i, 1), b.vertex(j, 1)) &&
         same_vertex(a.vertex(i, 2), b.vertex(j, 2));
}

// Consecutive boxes that lie close together become one rectangle.
class RunCollector {
 public:
  explicit RunCollector(std::vector<PixelRect>& out) : out_(out) {}
  ~RunCollector() { flush(); }
  void add(const PixelRect& r) {
    if (r.empty()) return;
    const PixelRect near{run_.x0 - kJoinDistance, run_.y0 - kJoinDistance, run_.x1 + kJoinDistance,
                         run_.y1 + kJoinDistance};
    if (!run_.empty() && !intersection(near, r).empty()) {
      run_ = bounding(run_, r);
      return;
    }
    flush();
    run_ = r;
  }
  void flush() {
    if (!run_.empty()) out_.push_back(run_);
    run_ = {};
  }

 private:
  std::vector<PixelRect>& out_;
  PixelRect run_;
};

// A long thin triangle (a line across the pitch: the ball's way to its rest point) has a box
// far larger than its pixels. One that big is cut along its longer side into slabs kSlab
// pixels long, each only as wide as the triangle (with its anti-aliasing pixel) inside it.
constexpr long kLargeBox = 48 * 48;
constexpr int kSlab = 24;

// The extent along the other axis of the triangle's part with `along` in [from, to].
std::pair<float, float> extent_within(const std::array<ImVec2, 3>& p, bool along_x, float from, float to) {
  float lo = std::numeric_limits<float>::max(), hi = -lo;
  const auto a = [&](const ImVec2& v) { return along_x ? v.x : v.y; };
  const auto b = [&](const ImVec2& v) { return along_x ? v.y : v.x; };
  for (int i = 0; i < 3; ++i) {
    const ImVec2 &u = p[i], &v = p[(i + 1) % 3];
    if (a(u) >= from && a(u) <= to) lo = std::min(lo, b(u)), hi = std::max(hi, b(u));
    for (const float cut : {from, to})  // where the edge u-v crosses the slab's sides
      if ((a(u) - cut) * (a(v) - cut) < 0) {
        const float at = b(u) + (b(v) - b(u)) * (cut - a(u)) / (a(v) - a(u));
        lo = std::min(lo, at), hi = std::max(hi, at);
      }
  }
  return {lo, hi};
}

// The changed triangle's pixels: its box, or for a large one its slabs (straight into `rects`,
// not through `runs`, which would join them into the box again).
void add_triangle_damage(const Triangles& q, unsigned t, const PixelRect& clip, RunCollector& runs,
                         std::vector<PixelRect>& rects) {
  const PixelRect box = q.box(t, clip);
  if (box.area() <= kLargeBox) {
    runs.add(box);
    return;
  }
  const std::array<ImVec2, 3> p{q.vertex(t, 0).pos, q.vertex(t, 1).pos, q.vertex(t, 2).pos};
  const bool along_x = box.x1 - box.x0 >= box.y1 - box.y0;
  const int start = along_x ? box.x0 : box.y0, end = along_x ? box.x1 : box.y1;
  runs.flush();
  // Slabs on a grid fixed to the screen: the slabs of a line's several triangles (and of its
  // old and new place) then coincide and join, instead of overlapping their neighbours.
  const int first = start >= 0 ? start / kSlab * kSlab : -((-start + kSlab - 1) / kSlab) * kSlab;
  for (int grid = first; grid < end; grid += kSlab) {
    const int s0 = std::max(start, grid), s1 = std::min(end, grid + kSlab);
    // The pixels [s0, s1) can be touched by the triangle's part up to one pixel outside them.
    const auto [lo, hi] = extent_within(p, along_x, static_cast<float>(s0 - 1), static_cast<float>(s1 + 1));
    if (lo > hi) continue;
    const int b0 = floor_px(lo), b1 = ceil_px(hi);
    rects.push_back(intersection(along_x ? PixelRect{s0, b0, s1, b1} : PixelRect{b0, s0, b1, s1}, box));
  }
}

// A rectangle of the same colour that only moved some of its edges along one axis (a progress
// bar that grew): only the pixels between each edge's old and new place can change, not the
// boxes of its two triangles. Appends those bands, or returns false for any other change.
bool add_moved_edges(const Triangles& o, const Triangles& n, unsigned t, const PixelRect& clip,
                     std::vector<PixelRect>& out) {
  const auto a = plain_rect(o, t), b = plain_rect(n, t);
  if (!a || !b || o.vertex(t, 0).col != n.vertex(t, 0).col) return false;
  const ImVec2 uv_a = o.vertex(t, 0).uv, uv_b = n.vertex(t, 0).uv;
  if (uv_a.x != uv_b.x || uv_a.y != uv_b.y) return false;
  const auto& [ax0, ay0, ax1, ay1] = *a;
  const auto& [bx0, by0, bx1, by1] = *b;
  const auto band = [](float from, float to) { return std::pair{floor_px(std::min(from, to)), ceil_px(std::max(from, to))}; };
  if (ay0 == by0 && ay1 == by1) {  // left and/or right edge moved
    for (const auto& [from, to] : {std::pair{ax0, bx0}, std::pair{ax1, bx1}}) {
      if (from == to) continue;
      const auto [x0, x1] = band(from, to);
      out.push_back(intersection({x0, floor_px(ay0), x1, ceil_px(ay1)}, clip));
    }
    return true;
  }
  if (ax0 == bx0 && ax1 == bx1) {  // top and/or bottom edge moved
    for (const auto& [from, to] : {std::pair{ay0, by0}, std::pair{ay1, by1}}) {
      if (from == to) continue;
      const auto [y0, y1] = band(from, to);
      out.push_back(intersection({floor_px(ax0), y0, ceil_px(ax1), y1}, clip));
    }
    return true;
  }
  return false;
}

// The damage of triangle `t`, which differs between `o` and `n` (the same shapes): its
// rectangle's moved edges, or its old and new boxes. Returns how many triangles after `t` that
// took too (1: the rectangle's second triangle).
unsigned add_changed_triangle(const Triangles& o, const Triangles& n, unsigned t, const PixelRect& old_clip,
                              const PixelRect& new_clip, RunCollector& old_runs, RunCollector& new_runs,
                              std::vector<PixelRect>& rects) {
  if (add_moved_edges(o, n, t, new_clip, rects)) return 1;
  add_triangle_damage(o, t, old_clip, old_runs, rects);
  add_triangle_damage(n, t, new_clip, new_runs, rects);
  return 0;
}

bool same_place(const ScreenRect& a, const ScreenRect& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
}

bool same_clip(const ImVec4& a, const ImVec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

// Overlapping rectangles become one (again until none overlap: a union may reach others).
// Rectangles that only touch stay apart (a line's slabs): their pixels are disjoint, and their
// box could be far larger.
void join_overlapping(std::vector<PixelRect>& rects) {
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (std::size_t j = i + 1; j < rects.size();) {
        if (intersection(rects[i], rects[j]).empty()) {
          ++j;
          continue;
        }
        rects[i] = bounding(rects[i], rects[j]);
        rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
  }
}

// The pairs whose union wastes the fewest pixels join until `max_rects` are left. Each
// rectangle keeps its best partner, so a join updates one row, not all pairs again.
void join_least_waste(std::vector<PixelRect>& rects, std::size_t max_rects) {
  const std::size_t n = rects.size();
  std::vector<bool> alive(n, true);
  std::vector<long> best(n);
  std::vector<std::size_t> partner(n);
  const auto waste = [&](std::size_t i, std::size_t j) {
    return bounding(rects[i], rects[j]).area() - rects[i].area() - rects[j].area();
  };
  const auto refresh = [&](std::size_t i) {
    best[i] = std::numeric_limits<long>::max();
    for (std::size_t j = 0; j < n; ++j) {
      if (!alive[j] || j == i) continue;
      if (const long w = waste(i, j); w < best[i]) best[i] = w, partner[i] = j;
    }
  };
  for (std::size_t i = 0; i < n; ++i) refresh(i);
  for (std::size_t left = n; left > max_rects; --left) {
    std::size_t i = n;
    for (std::size_t k = 0; k < n; ++k)
      if (alive[k] && (i == n || best[k] < best[i])) i = k;
    const std::size_t j = partner[i];
    rects[i] = bounding(rects[i], rects[j]);
    alive[j] = false;
    refresh(i);
    for (std::size_t k = 0; k < n; ++k) {
      if (!alive[k] || k == i) continue;
      if (partner[k] == i || partner[k] == j) refresh(k);
      else if (const long w = waste(k, i); w < best[k]) best[k] = w, partner[k] = i;
    }
  }
  std::size_t out = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (alive[k]) rects[out++] = rects[k];
  rects.resize(out);
}

// Above this many rectangles the pairwise joins (cubic at worst) start from tile_spans.
constexpr std::size_t kExactMerge = 64;
// tile_spans' first tile side, and the most pieces it hands on (else it doubles the side).
constexpr int kTile = 32;
constexpr std::size_t kMaxSpans = 64;

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The rectangles cut to a grid of `tile`-pixel tiles fixed to the screen: each tile keeps the
// box of what falls inside it, a row's consecutive touched tiles become one span (their boxes'
// box), and spans over the same columns in consecutive rows one rectangle. Disjoint, covering
// every input pixel, and at most a tile's side of waste around each change.
std::vector<PixelRect> spans_at(const std::vector<PixelRect>& rects, const PixelRect& all, int tile) {
  const int tx0 = floor_div(all.x0, tile), ty0 = floor_div(all.y0, tile);
  const int cols = floor_div(all.x1 - 1, tile) - tx0 + 1, rows = floor_div(all.y1 - 1, tile) - ty0 + 1;
  std::vector<PixelRect> cells(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  const auto cell = [&](int c, int r) -> PixelRect& { return cells[static_cast<std::size_t>(r * cols + c)]; };
  for (const PixelRect& rect : rects)
    for (int r = floor_div(rect.y0, tile) - ty0; r <= floor_div(rect.y1 - 1, tile) - ty0; ++r)
      for (int c = floor_div(rect.x0, tile) - tx0; c <= floor_div(rect.x1 - 1, tile) - tx0; ++c) {
        const int x = (tx0 + c) * tile, y = (ty0 + r) * tile;
        cell(c, r) = bounding(cell(c, r), intersection(rect, {x, y, x + tile, y + tile}));
      }
  struct Span {
    int c0, c1;
    PixelRect box;
  };
  std::vector<Span> spans;
  std::vector<std::size_t> above, here;  // the spans reaching the row above, and this row
  for (int r = 0; r < rows; ++r, std::swap(above, here)) {
    here.clear();
    for (int c = 0; c < cols;) {
      if (cell(c, r).empty()) {
        ++c;
        continue;
      }
      Span span{c, c, {}};
      for (; span.c1 < cols && !cell(span.c1, r).empty(); ++span.c1) span.box = bounding(span.box, cell(span.c1, r));
      c = span.c1;
      // The same columns touched in the row above: that rectangle grows down.
      const auto same = std::find_if(above.begin(), above.end(), [&](std::size_t k) {
        return spans[k].c0 == span.c0 && spans[k].c1 == span.c1;
      });
      if (same != above.end()) {
        spans[*same].box = bounding(spans[*same].box, span.box);
        here.push_back(*same);
      } else {
        here.push_back(spans.size());
        spans.push_back(span);
      }
    }
  }
  std::vector<PixelRect> out;
  out.reserve(spans.size());
  for (const Span& s : spans) out.push_back(s.box);
  return out;
}

std::vector<PixelRect> tile_spans(const std::vector<PixelRect>& rects) {
  PixelRect all;
  for (const PixelRect& r : rects) all = bounding(all, r);
  const int side = std::max(all.x1 - all.x0, all.y1 - all.y0);
  for (int tile = kTile;; tile *= 2) {
    std::vector<PixelRect> spans = spans_at(rects, all, tile);
    if (spans.size() <= kMaxSpans || tile >= side) return spans;
  }
}

}  // namespace

PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
  const PixelRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  return r.empty() ? PixelRect{} : r;
}

PixelRect scissor_box(const ImVec4& clip, int framebuffer_height) {
  // As imgui_impl_opengl3 computes it (truncations included), back in top-left rows.
  if (clip.z <= clip.x || clip.w <= clip.y) return {};
  const int x = static_cast<int>(clip.x), w = static_cast<int>(clip.z - clip.x);
  const int y = static_cast<int>(static_cast<float>(framebuffer_height) - clip.w), h = static_cast<int>(clip.w - clip.y);
  const PixelRect r{x, framebuffer_height - y - h, x + w, framebuffer_height - y};
  return r.empty() ? PixelRect{} : r;
}

void take_snapshot(const ImDrawData& data, const FieldBackground& background, int framebuffer_width,
                   int framebuffer_height, FrameSnapshot& out) {
  out.valid = true;
  out.width = framebuffer_width;
  out.height = framebuffer_height;
  out.display_pos = data.DisplayPos;
  out.scale = data.FramebufferScale;
  out.background = background;
  out.lists.resize(static_cast<std::size_t>(std::max(0, data.CmdListsCount)));
  for (int i = 0; i < data.CmdListsCount; ++i) {
    const ImDrawList& list = *data.CmdLists[i];
    DrawListCopy& copy = out.lists[static_cast<std::size_t>(i)];
    copy.vertices.assign(list.VtxBuffer.begin(), list.VtxBuffer.end());
    copy.indices.assign(list.IdxBuffer.begin(), list.IdxBuffer.end());
    copy.commands.clear();
    for (const ImDrawCmd& cmd : list.CmdBuffer)
      copy.commands.push_back({cmd.ClipRect, cmd.TextureId, cmd.VtxOffset, cmd.IdxOffset, cmd.ElemCount,
                               cmd.UserCallback != nullptr});
  }
}

namespace {

// Whether two frames can be compared command by command: the same size, the plain mapping the
// scissor boxes assume (no offset, one framebuffer pixel per unit), the same pitch, the same
// lists, and nothing but the font texture's triangles (a callback or another texture draws
// what the lists do not show).
bool comparable(const FrameSnapshot& before, const FrameSnapshot& after, ImTextureID font) {
  if (!before.valid || !after.valid || before.width != after.width || before.height != after.height) return false;
  for (const FrameSnapshot* s : {&before, &after})
    if (s->display_pos.x != 0 || s->display_pos.y != 0 || s->scale.x != 1 || s->scale.y != 1) return false;
  const FieldBackground& a = before.background;
  const FieldBackground& b = after.background;
  if (a.x0 != b.x0 || a.y0 != b.y0 || a.x1 != b.x1 || a.y1 != b.y1) return false;
  if (before.lists.size() != after.lists.size()) return false;
  for (const FrameSnapshot* s : {&before, &after})
    for (const DrawListCopy& list : s->lists)
      for (const DrawCommandCopy& cmd : list.commands) {
        if (cmd.callback || (cmd.texture != font && cmd.elem_count > 0)) return false;
        if (!Triangles{list, cmd}.in_bounds()) return false;
      }
  return true;
}

enum class HeatmapDamage { None, Texels, WholePitch };

// The heatmap under the pitch changed (another show, camera, parameter): the pitch again, not
// the panels and the timeline beside it (the copy of the heatmap lies on the pitch only); for
// only a new render of the same picture's values, the render after the last frame's, only the
// changed texels' pixels (then the changes inside the pitch are kept, not dropped later).
HeatmapDamage heatmap_damage(const FieldBackground& a, const FieldBackground& b, const PixelRect& screen,
                             std::vector<PixelRect>& rects) {
  const bool changed = a.heatmap_framebuffer != b.heatmap_framebuffer || a.heatmap_direct != b.heatmap_direct ||
                       a.heatmap_generation != b.heatmap_generation || a.heatmap_width != b.heatmap_width ||
                       a.heatmap_height != b.heatmap_height;
  if (!changed) return HeatmapDamage::None;
  const bool texels = b.heatmap_direct && a.heatmap_direct == b.heatmap_direct && b.heatmap_changes &&
                      b.heatmap_render == a.heatmap_render + 1 && same_place(a.heatmap_pitch, b.heatmap_pitch) &&
                      a.heatmap_swapped == b.heatmap_swapped && a.heatmap_width == b.heatmap_width &&
                      a.heatmap_height == b.heatmap_height;
  if (!texels) {
    rects.push_back(intersection(pitch_pixels(b), screen));
    return HeatmapDamage::WholePitch;
  }
  for (const TexelRect& t : *b.heatmap_changes) rects.push_back(intersection(texels_on_screen(b, t), screen));
  return HeatmapDamage::Texels;
}

// What differs between one command of a list and the same command a frame later.
void command_damage(const DrawListCopy& old_list, const DrawCommandCopy& oc, const DrawListCopy& new_list,
                    const DrawCommandCopy& nc, const PixelRect& screen, int height, std::vector<unsigned char>& changed,
                    std::vector<PixelRect>& rects) {
  const PixelRect old_clip = intersection(scissor_box(oc.clip_rect, height), screen);
  const PixelRect new_clip = intersection(scissor_box(nc.clip_rect, height), screen);
  if (!same_clip(oc.clip_rect, nc.clip_rect) || oc.texture != nc.texture) {
    if (oc.elem_count > 0) rects.push_back(old_clip);
    if (nc.elem_count > 0) rects.push_back(new_clip);
    return;
  }
  const Triangles o{old_list, oc}, n{new_list, nc};
  RunCollector old_runs(rects), new_runs(rects);
  if (o.count() == n.count() && o.same_indices(n)) {  // same shapes, some moved or recoloured
    // Each vertex compared once (not once per triangle that uses it, through the indices).
    const auto [lo, hi] = n.vertex_range();
    changed.assign(hi - lo, 0);
    o.mark_changed_vertices(n, lo, hi, changed);
    for (unsigned t = 0; t < n.count(); ++t)
      if (n.uses_changed_vertex(t, lo, changed)) t += add_changed_triangle(o, n, t, old_clip, new_clip, old_runs, new_runs, rects);
    return;
  }
  const unsigned common = std::min(o.count(), n.count());
  unsigned prefix = 0;
  while (prefix < common && same_triangle(o, prefix, n, prefix)) ++prefix;
  if (prefix == o.count() && prefix == n.count()) return;
  if (o.count() == n.count()) {  // same shapes in another order
    for (unsigned t = prefix; t < common; ++t)
      if (!same_triangle(o, t, n, t)) t += add_changed_triangle(o, n, t, old_clip, new_clip, old_runs, new_runs, rects);
    return;
  }
  // A text grew or shrank (a counter's digits): the triangles after it are the same ones
  // shifted in the buffer, so compare from the end too.
  unsigned suffix = 0;
  while (suffix < common - prefix && same_triangle(o, o.count() - 1 - suffix, n, n.count() - 1 - suffix)) ++suffix;
  for (unsigned t = prefix; t < o.count() - suffix; ++t) add_triangle_damage(o, t, old_clip, old_runs, rects);
  for (unsigned t = prefix; t < n.count() - suffix; ++t) add_triangle_damage(n, t, new_clip, new_runs, rects);
}

}  // namespace

std::optional<std::vector<PixelRect>> damage_between(const FrameSnapshot& before, const FrameSnapshot& after,
                                                     ImTextureID font, std::size_t max_rects) {
  if (!comparable(before, after, font)) return std::nullopt;
  const PixelRect screen{0, 0, after.width, after.height};
  std::vector<PixelRect> rects;
  const HeatmapDamage heatmap = heatmap_damage(before.background, after.background, screen, rects);
  std::vector<unsigned char> changed;  // per vertex of a command: differs from the last frame's
  for (std::size_t l = 0; l < after.lists.size(); ++l) {
    const DrawListCopy& old_list = before.lists[l];
    const DrawListCopy& new_list = after.lists[l];
    if (old_list.commands.size() != new_list.commands.size()) {  // a window's content was regrouped
      for (const DrawListCopy* list : {&old_list, &new_list})
        for (const DrawCommandCopy& cmd : list->commands)
          if (cmd.elem_count > 0) rects.push_back(intersection(scissor_box(cmd.clip_rect, after.height), screen));
      continue;
    }
    for (std::size_t c = 0; c < new_list.commands.size(); ++c)
      command_damage(old_list, old_list.commands[c], new_list, new_list.commands[c], screen, after.height, changed, rects);
  }
  // Inside the redrawn pitch a change needs nothing more; left in, hundreds of them (the
  // decisions' arrows and labels) would make merge_rects box them with the panels' changes.
  const bool whole_pitch = heatmap == HeatmapDamage::WholePitch;
  const PixelRect pitch = whole_pitch ? rects.front() : PixelRect{};
  const auto inside_pitch = [&](const PixelRect& r) { return !pitch.empty() && intersection(r, pitch) == r; };
  std::vector<PixelRect> kept;
  if (!pitch.empty()) kept.push_back(pitch);
  for (std::size_t i = whole_pitch ? 1 : 0; i < rects.size(); ++i)
    if (!rects[i].empty() && !inside_pitch(rects[i])) kept.push_back(rects[i]);
  return merge_rects(std::move(kept), max_rects);
}

std::vector<PixelRect> merge_rects(std::vector<PixelRect> rects, std::size_t max_rects) {
  max_rects = std::max<std::size_t>(1, max_rects);
  std::erase_if(rects, [](const PixelRect& r) { return r.empty(); });
  // Many changes (the decisions' arrows and labels, the side panel's text): first the tiles
  // they touch, so the pairwise joins below start from a few disjoint pieces near their pixels.
  if (rects.size() > kExactMerge) rects = tile_spans(rects);
  join_overlapping(rects);
  if (rects.size() <= max_rects) return rects;
  join_least_waste(rects, max_rects);
  join_overlapping(rects);  // a join's box may reach a third rectangle
  return rects;
}

}  // namespace fieldlens::render
