#include "app/render/partial_frame.h"

#include <algorithm>

#include "backends/imgui_impl_opengl3.h"

#include "app/render/field_renderer.h"
#include "app/render/gl.h"

namespace fieldlens::render {
namespace {

void scissor_to(const PixelRect& r, int framebuffer_height) {
  glScissor(r.x0, framebuffer_height - r.y1, r.x1 - r.x0, r.y1 - r.y0);
}

// clear_field_background's clears (or the heatmap's copy), inside `rect` only; a rectangle on
// the pitch needs only the grass one (each scissored clear is a draw of its own in Mesa, with its
// own state, on the window's thread).
void clear_background_in(const FieldBackground& bg, const PixelRect& rect, int framebuffer_height) {
  glEnable(GL_SCISSOR_TEST);
  const PixelRect grass = intersection(pitch_pixels(bg), rect);
  if (grass != rect) {
    scissor_to(rect, framebuffer_height);
    glClearColor(kFieldMargin[0], kFieldMargin[1], kFieldMargin[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (!grass.empty()) {
    scissor_to(grass, framebuffer_height);
    if (!copy_heatmap_composite(bg, framebuffer_height)) {  // the heatmap lies where the grass would
      glClearColor(kFieldGrass[0], kFieldGrass[1], kFieldGrass[2], 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  }
  glDisable(GL_SCISSOR_TEST);
}

// Per triangle of `list`: the box of its corners, 1 px wider; and per run of kChunk
// consecutive triangles (one shape's, mostly) the box of theirs, so that a rectangle skips a
// run far from it with one test instead of kChunk.
constexpr unsigned kChunk = 32;
struct TriangleBoxes {
  std::vector<ImVec4> triangles, chunks;
};

bool misses(const ImVec4& box, const ImVec4& clip) {
  return box.z < clip.x || box.x > clip.z || box.w < clip.y || box.y > clip.w;
}

void triangle_boxes(const ImDrawList& list, TriangleBoxes& boxes) {
  const auto count = static_cast<std::size_t>(list.IdxBuffer.Size / 3);
  boxes.triangles.resize(count);
  boxes.chunks.assign((count + kChunk - 1) / kChunk, ImVec4(1e30f, 1e30f, -1e30f, -1e30f));
  for (const ImDrawCmd& cmd : list.CmdBuffer)
    for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
      const unsigned at = cmd.IdxOffset + i;
      const ImVec2 a = list.VtxBuffer[static_cast<int>(cmd.VtxOffset + list.IdxBuffer[static_cast<int>(at)])].pos;
      const ImVec2 b = list.VtxBuffer[static_cast<int>(cmd.VtxOffset + list.IdxBuffer[static_cast<int>(at + 1)])].pos;
      const ImVec2 c = list.VtxBuffer[static_cast<int>(cmd.VtxOffset + list.IdxBuffer[static_cast<int>(at + 2)])].pos;
      const ImVec4 box(std::min({a.x, b.x, c.x}) - 1, std::min({a.y, b.y, c.y}) - 1, std::max({a.x, b.x, c.x}) + 1,
                       std::max({a.y, b.y, c.y}) + 1);
      boxes.triangles[at / 3] = box;
      ImVec4& chunk = boxes.chunks[at / 3 / kChunk];
      chunk = ImVec4(std::min(chunk.x, box.x), std::min(chunk.y, box.y), std::max(chunk.z, box.z), std::max(chunk.w, box.w));
    }
}

// Per vertex of a list: the last batch that took it, and its index there.
struct VertexTags {
  std::vector<unsigned> batch_of;
  std::vector<ImDrawIdx> moved_to;
  void reset(std::size_t vertices) {
    batch_of.assign(vertices, 0);
    moved_to.resize(vertices);
  }
};

// Calls visit(t) for each triangle t of `cmd` whose box reaches `clip`, in order, skipping the
// runs whose box does not; stops early when visit returns false (and then returns false).
template <typename Visit>
bool each_triangle_reaching(const TriangleBoxes& boxes, const ImDrawCmd& cmd, const ImVec4& clip, Visit&& visit) {
  const unsigned first = cmd.IdxOffset / 3, end = first + cmd.ElemCount / 3;
  for (unsigned t = first; t < end;) {
    const unsigned chunk_end = std::min(end, (t / kChunk + 1) * kChunk);
    if (misses(boxes.chunks[t / kChunk], clip)) {
      t = chunk_end;
      continue;
    }
    for (; t < chunk_end; ++t)
      if (!misses(boxes.triangles[t], clip) && !visit(t)) return false;
  }
  return true;
}

// Appends the triangles of `cmd` (over `vertices` / `indices`) whose boxes reach `clip`, in their
// order, each vertex once per `batch`; indices are relative to `base`, the batch's first vertex.
void append_triangles_in(const ImVector<ImDrawVert>& vertices, const ImVector<ImDrawIdx>& indices,
                         const ImDrawCmd& cmd, const TriangleBoxes& boxes, const ImVec4& clip,
                         unsigned batch, unsigned base, VertexTags& tags, ImVector<ImDrawVert>& out_vertices,
                         ImVector<ImDrawIdx>& out_indices) {
  each_triangle_reaching(boxes, cmd, clip, [&](unsigned t) {
    for (unsigned k = 0; k < 3; ++k) {
      const unsigned v = cmd.VtxOffset + indices[static_cast<int>(3 * t + k)];
      if (tags.batch_of[v] != batch) {
        tags.batch_of[v] = batch;
        tags.moved_to[v] = static_cast<ImDrawIdx>(static_cast<unsigned>(out_vertices.Size) - base);
        out_vertices.push_back(vertices[static_cast<int>(v)]);
      }
      out_indices.push_back(tags.moved_to[v]);
    }
    return true;
  });
}

// Whether every triangle of `cmd` that reaches `clip` lies inside it (its box, fringe
// included), so that drawing it unscissored paints only pixels inside `clip`.
bool all_inside(const TriangleBoxes& boxes, const ImDrawCmd& cmd, const ImVec4& clip) {
  return each_triangle_reaching(boxes, cmd, clip, [&](unsigned t) {
    const ImVec4& b = boxes.triangles[t];
    return b.x >= clip.x && b.y >= clip.y && b.z <= clip.z && b.w <= clip.w;
  });
}

// Every rectangle's background, cleared before any of them is drawn, so that the rectangles
// whose triangles all lie inside them can go out as one draw after it (draw_in_one_call). The
// rectangles are disjoint (merge_rects), so the order is the same picture.
struct ClearJob {
  const FieldBackground* background;
  const std::vector<PixelRect>* rects;
  int framebuffer_height;
};

void clear_callback(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto& job = *static_cast<const ClearJob*>(cmd->UserCallbackData);
  for (const PixelRect& rect : *job.rects) clear_background_in(*job.background, rect, job.framebuffer_height);
  glEnable(GL_SCISSOR_TEST);  // the backend set it up so for its commands
}

// Builds the output list's commands: a command continues the last one while the scissor and
// texture are the same (one rectangle's shapes, each a command of its own in ImGui's list since
// end_shape; all the unscissored rectangles' triangles) and its indices still fit from the last
// one's base vertex.
class CommandWriter {
 public:
  explicit CommandWriter(ImDrawList& out) : out_(out) {}
  // The command to append up to `max_vertices` vertices to, with this clip and texture; its
  // number tells VertexTags which vertices it already holds.
  const ImDrawCmd& command_for(const ImVec4& clip, ImTextureID texture, unsigned max_vertices, unsigned& number) {
    const bool fits = static_cast<unsigned>(out_.VtxBuffer.Size) - open_base_ + max_vertices <= kMaxIndex;
    if (!open_ || !fits || !same(out_.CmdBuffer.back().ClipRect, clip) || out_.CmdBuffer.back().TextureId != texture) {
      close();
      ImDrawCmd cmd;
      cmd.ClipRect = clip;
      cmd.TextureId = texture;
      cmd.VtxOffset = static_cast<unsigned>(out_.VtxBuffer.Size);
      cmd.IdxOffset = static_cast<unsigned>(out_.IdxBuffer.Size);
      out_.CmdBuffer.push_back(cmd);
      open_ = true;
      open_base_ = cmd.VtxOffset;
      ++number_;
    }
    number = number_;
    return out_.CmdBuffer.back();
  }
  // Ends the open command (its element count from the indices appended meanwhile); one that
  // got none is dropped.
  void close() {
    if (!open_) return;
    ImDrawCmd& cmd = out_.CmdBuffer.back();
    cmd.ElemCount = static_cast<unsigned>(out_.IdxBuffer.Size) - cmd.IdxOffset;
    if (cmd.ElemCount == 0) out_.CmdBuffer.pop_back();
    open_ = false;
  }
  void callback(ImDrawCallback function, void* data) {
    close();
    ImDrawCmd cmd;
    cmd.UserCallback = function;
    cmd.UserCallbackData = data;
    out_.CmdBuffer.push_back(cmd);
  }

 private:
  static constexpr unsigned kMaxIndex = (1u << (8 * sizeof(ImDrawIdx))) - 1;
  static bool same(const ImVec4& a, const ImVec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }
  ImDrawList& out_;
  bool open_ = false;
  unsigned open_base_ = 0;
  unsigned number_ = 0;
};

}  // namespace

// All rectangles in one ImGui_ImplOpenGL3_RenderDrawData call: one list holding a callback that
// clears them all, then the triangles that reach each (each command with its own base vertex).
// One upload: llvmpipe flushes its whole scene whenever a buffer the scene still reads is
// overwritten, which one call per rectangle did each time.
void draw_frame_in_rects(ImDrawData& data, const FieldBackground& background, int framebuffer_width,
                         int framebuffer_height, const std::vector<PixelRect>& rects) {
  struct Source {
    TriangleBoxes boxes;
    VertexTags tags;  // a batch is one output command
  };
  std::vector<Source> sources(static_cast<std::size_t>(data.CmdListsCount));
  for (int l = 0; l < data.CmdListsCount; ++l) {
    Source& s = sources[static_cast<std::size_t>(l)];
    triangle_boxes(*data.CmdLists[l], s.boxes);
    s.tags.reset(static_cast<std::size_t>(data.CmdLists[l]->VtxBuffer.Size));
  }
  ImDrawList out(nullptr);  // only its buffers are used
  CommandWriter writer(out);
  std::vector<PixelRect> on_screen;
  const PixelRect screen{0, 0, framebuffer_width, framebuffer_height};
  for (const PixelRect& wanted : rects)
    if (const PixelRect rect = intersection(wanted, screen); !rect.empty()) on_screen.push_back(rect);
  if (on_screen.empty()) return;
  ClearJob clears{&background, &on_screen, framebuffer_height};
  writer.callback(clear_callback, &clears);
  // A rectangle whose triangles all lie inside it needs no scissor: those rectangles' triangles
  // go out first, as one command over the whole framebuffer (the rectangles are disjoint and
  // cleared already, so their order does not matter); each of the others, with a triangle
  // reaching out of it (a pitch line), is drawn cut to itself.
  const auto each_command_in = [&](const PixelRect& rect, const auto& visit) {
    for (int l = 0; l < data.CmdListsCount; ++l)
      for (const ImDrawCmd& original : data.CmdLists[l]->CmdBuffer) {
        const PixelRect box = intersection(scissor_box(original.ClipRect, framebuffer_height), rect);
        if (box.empty() || original.UserCallback) continue;
        visit(l, original, ImVec4(static_cast<float>(box.x0), static_cast<float>(box.y0), static_cast<float>(box.x1),
                                  static_cast<float>(box.y1)));
      }
  };
  const auto append = [&](int l, const ImDrawCmd& original, const ImVec4& clip, const ImVec4& command_clip) {
    Source& s = sources[static_cast<std::size_t>(l)];
    unsigned number = 0;
    const ImDrawCmd& cmd = writer.command_for(command_clip, original.TextureId, original.ElemCount, number);
    append_triangles_in(data.CmdLists[l]->VtxBuffer, data.CmdLists[l]->IdxBuffer, original, s.boxes, clip, number,
                        cmd.VtxOffset, s.tags, out.VtxBuffer, out.IdxBuffer);
  };
  std::vector<bool> contained(on_screen.size(), true);
  for (std::size_t r = 0; r < on_screen.size(); ++r)
    each_command_in(on_screen[r], [&](int l, const ImDrawCmd& original, const ImVec4& clip) {
      if (contained[r]) contained[r] = all_inside(sources[static_cast<std::size_t>(l)].boxes, original, clip);
    });
  const ImVec4 whole(0, 0, static_cast<float>(framebuffer_width), static_cast<float>(framebuffer_height));
  for (std::size_t r = 0; r < on_screen.size(); ++r)
    if (contained[r])
      each_command_in(on_screen[r], [&](int l, const ImDrawCmd& original, const ImVec4& clip) {
        append(l, original, clip, whole);
      });
  for (std::size_t r = 0; r < on_screen.size(); ++r)
    if (!contained[r])
      each_command_in(on_screen[r], [&](int l, const ImDrawCmd& original, const ImVec4& clip) {
        append(l, original, clip, clip);
      });
  writer.close();
  ImDrawList* lists[] = {&out};
  ImDrawData pass = data;
  pass.CmdLists = lists;
  pass.CmdListsCount = 1;
  pass.TotalIdxCount = out.IdxBuffer.Size;
  pass.TotalVtxCount = out.VtxBuffer.Size;
  ImGui_ImplOpenGL3_RenderDrawData(&pass);
  glDisable(GL_SCISSOR_TEST);
}


const std::vector<PixelRect>& PartialRedraw::draw(ImDrawData& data, FieldRenderer& renderer, int framebuffer_width,
                                                  int framebuffer_height, bool full) {
  std::optional<std::vector<PixelRect>> damage;
  if (enabled_) {
    take_snapshot(data, renderer.background(), framebuffer_width, framebuffer_height, current_);
    // Each rectangle's commands need their own base vertex: without them (a GL before 3.2;
    // the window's and the headless contexts are 3.3) the frame is drawn whole.
    const bool base_vertices = ImGui::GetIO().BackendFlags & ImGuiBackendFlags_RendererHasVtxOffset;
    if (!full && !renderer.static_field() && base_vertices)
      damage = damage_between(last_, current_, ImGui::GetIO().Fonts->TexID);
    std::swap(last_, current_);
  }
  if (damage) {
    draw_frame_in_rects(data, renderer.background(), framebuffer_width, framebuffer_height, *damage);
    drawn_ = std::move(*damage);
    return drawn_;
  }
  renderer.draw_background(framebuffer_width, framebuffer_height, data.FramebufferScale.x);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  drawn_.assign(1, PixelRect{0, 0, framebuffer_width, framebuffer_height});
  return drawn_;
}

}  // namespace fieldlens::render
