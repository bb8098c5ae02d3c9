#include "app/render/partial_frame.h"

#include <cmath>

#include "backends/imgui_impl_opengl3.h"

#include "app/render/frame_renderer.h"
#include "app/render/gl.h"

namespace fieldlens::render {
namespace {

void scissor_to(const PixelRect& r, int framebuffer_height) {
  glScissor(r.x0, framebuffer_height - r.y1, r.x1 - r.x0, r.y1 - r.y0);
}

// clear_field_background's two clears, inside `rect` only.
void clear_background_in(const FieldBackground& bg, const PixelRect& rect, int framebuffer_height) {
  glEnable(GL_SCISSOR_TEST);
  scissor_to(rect, framebuffer_height);
  glClearColor(kFieldMargin[0], kFieldMargin[1], kFieldMargin[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const PixelRect grass = intersection(
      {static_cast<int>(std::lround(bg.x0)), static_cast<int>(std::lround(bg.y0)), static_cast<int>(std::lround(bg.x1)),
       static_cast<int>(std::lround(bg.y1))},
      rect);
  if (!grass.empty()) {
    scissor_to(grass, framebuffer_height);
    glClearColor(kFieldGrass[0], kFieldGrass[1], kFieldGrass[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

void draw_frame_in_rects(ImDrawData& data, const FieldBackground& background, int framebuffer_width,
                         int framebuffer_height, const std::vector<PixelRect>& rects) {
  std::vector<ImVec4> clips;
  for (int l = 0; l < data.CmdListsCount; ++l)
    for (const ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer) clips.push_back(cmd.ClipRect);
  const PixelRect screen{0, 0, framebuffer_width, framebuffer_height};
  for (const PixelRect& wanted : rects) {
    const PixelRect rect = intersection(wanted, screen);
    if (rect.empty()) continue;
    clear_background_in(background, rect, framebuffer_height);
    // Integer clip rectangles: the backend's truncations then give exactly the box cut here.
    std::size_t k = 0;
    for (int l = 0; l < data.CmdListsCount; ++l)
      for (ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer) {
        const PixelRect box = intersection(scissor_box(clips[k++], framebuffer_height), rect);
        cmd.ClipRect = box.empty() ? ImVec4(0, 0, 0, 0)
                                   : ImVec4(static_cast<float>(box.x0), static_cast<float>(box.y0),
                                            static_cast<float>(box.x1), static_cast<float>(box.y1));
      }
    ImGui_ImplOpenGL3_RenderDrawData(&data);
  }
  std::size_t k = 0;
  for (int l = 0; l < data.CmdListsCount; ++l)
    for (ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer) cmd.ClipRect = clips[k++];
}

const std::vector<PixelRect>& PartialRedraw::draw(ImDrawData& data, FrameRenderer& renderer, int framebuffer_width,
                                                  int framebuffer_height, bool full) {
  std::optional<std::vector<PixelRect>> damage;
  if (enabled_) {
    take_snapshot(data, renderer.background(), framebuffer_width, framebuffer_height, current_);
    if (!full && !renderer.static_field()) damage = damage_between(last_, current_, ImGui::GetIO().Fonts->TexID);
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
