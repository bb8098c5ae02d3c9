#include "app/render/dirty_region.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace fieldlens::render {
namespace {

// Boxes of changed triangles closer than this (pixels) grow one rectangle: an object's
// triangles are consecutive, so a moved player becomes one or two rectangles, not hundreds.
constexpr int kJoinDistance = 8;

bool same_vertex(const ImDrawVert& a, const ImDrawVert& b) { return std::memcmp(&a, &b, sizeof(ImDrawVert)) == 0; }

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
    for (unsigned i = 0; i < command.elem_count; ++i)
      if (command.vtx_offset + list.indices[command.idx_offset + i] >= list.vertices.size()) return false;
    return true;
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

bool same_clip(const ImVec4& a, const ImVec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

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

std::optional<std::vector<PixelRect>> damage_between(const FrameSnapshot& before, const FrameSnapshot& after,
                                                     ImTextureID font, std::size_t max_rects) {
  if (!before.valid || !after.valid || before.width != after.width || before.height != after.height) return std::nullopt;
  // Only the plain mapping the scissor boxes assume (no offset, one framebuffer pixel per unit).
  for (const FrameSnapshot* s : {&before, &after})
    if (s->display_pos.x != 0 || s->display_pos.y != 0 || s->scale.x != 1 || s->scale.y != 1) return std::nullopt;
  const FieldBackground& a = before.background;
  const FieldBackground& b = after.background;
  if (a.x0 != b.x0 || a.y0 != b.y0 || a.x1 != b.x1 || a.y1 != b.y1) return std::nullopt;
  // The heatmap under the pitch changed (another show, camera, parameter): all of it again.
  if (a.heatmap_framebuffer != b.heatmap_framebuffer || a.heatmap_generation != b.heatmap_generation ||
      a.heatmap_width != b.heatmap_width || a.heatmap_height != b.heatmap_height)
    return std::nullopt;
  if (before.lists.size() != after.lists.size()) return std::nullopt;
  for (const FrameSnapshot* s : {&before, &after})
    for (const DrawListCopy& list : s->lists)
      for (const DrawCommandCopy& cmd : list.commands) {
        if (cmd.callback || (cmd.texture != font && cmd.elem_count > 0)) return std::nullopt;
        if (!Triangles{list, cmd}.in_bounds()) return std::nullopt;
      }

  const PixelRect screen{0, 0, after.width, after.height};
  const int height = after.height;
  std::vector<PixelRect> rects;
  for (std::size_t l = 0; l < after.lists.size(); ++l) {
    const DrawListCopy& old_list = before.lists[l];
    const DrawListCopy& new_list = after.lists[l];
    if (old_list.commands.size() != new_list.commands.size()) {  // a window's content was regrouped
      for (const DrawListCopy* list : {&old_list, &new_list})
        for (const DrawCommandCopy& cmd : list->commands)
          if (cmd.elem_count > 0) rects.push_back(intersection(scissor_box(cmd.clip_rect, height), screen));
      continue;
    }
    for (std::size_t c = 0; c < new_list.commands.size(); ++c) {
      const DrawCommandCopy& oc = old_list.commands[c];
      const DrawCommandCopy& nc = new_list.commands[c];
      const PixelRect old_clip = intersection(scissor_box(oc.clip_rect, height), screen);
      const PixelRect new_clip = intersection(scissor_box(nc.clip_rect, height), screen);
      if (!same_clip(oc.clip_rect, nc.clip_rect) || oc.texture != nc.texture) {
        if (oc.elem_count > 0) rects.push_back(old_clip);
        if (nc.elem_count > 0) rects.push_back(new_clip);
        continue;
      }
      const Triangles o{old_list, oc}, n{new_list, nc};
      const unsigned common = std::min(o.count(), n.count());
      unsigned prefix = 0;
      while (prefix < common && same_triangle(o, prefix, n, prefix)) ++prefix;
      if (prefix == o.count() && prefix == n.count()) continue;
      RunCollector old_runs(rects), new_runs(rects);
      if (o.count() == n.count()) {  // same shapes, some moved or recoloured
        for (unsigned t = prefix; t < common; ++t) {
          if (same_triangle(o, t, n, t)) continue;
          if (add_moved_edges(o, n, t, new_clip, rects)) {
            ++t;  // both triangles of the rectangle
            continue;
          }
          old_runs.add(o.box(t, old_clip));
          new_runs.add(n.box(t, new_clip));
        }
        continue;
      }
      // A text grew or shrank (a counter's digits): the triangles after it are the same ones
      // shifted in the buffer, so compare from the end too.
      unsigned suffix = 0;
      while (suffix < common - prefix && same_triangle(o, o.count() - 1 - suffix, n, n.count() - 1 - suffix)) ++suffix;
      for (unsigned t = prefix; t < o.count() - suffix; ++t) old_runs.add(o.box(t, old_clip));
      for (unsigned t = prefix; t < n.count() - suffix; ++t) new_runs.add(n.box(t, new_clip));
    }
  }
  rects.erase(std::remove_if(rects.begin(), rects.end(), [](const PixelRect& r) { return r.empty(); }), rects.end());
  return merge_rects(std::move(rects), max_rects);
}

std::vector<PixelRect> merge_rects(std::vector<PixelRect> rects, std::size_t max_rects) {
  max_rects = std::max<std::size_t>(1, max_rects);
  if (rects.size() > 256) {  // scattered changes all over: the pairwise merging below is quadratic
    PixelRect all;
    for (const PixelRect& r : rects) all = bounding(all, r);
    return {all};
  }
  for (bool merged = true; merged;) {  // overlapping or touching: one rectangle
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j) {
        const PixelRect& r = rects[i];
        const PixelRect near{r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y1 + 1};
        if (intersection(near, rects[j]).empty()) continue;
        rects[i] = bounding(rects[i], rects[j]);
        rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
        break;
      }
  }
  while (rects.size() > max_rects) {  // the pair whose union wastes the fewest pixels
    std::size_t best_i = 0, best_j = 1;
    long best = std::numeric_limits<long>::max();
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j) {
        const long waste = bounding(rects[i], rects[j]).area() - rects[i].area() - rects[j].area();
        if (waste < best) best = waste, best_i = i, best_j = j;
      }
    rects[best_i] = bounding(rects[best_i], rects[best_j]);
    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(best_j));
  }
  return rects;
}

}  // namespace fieldlens::render
