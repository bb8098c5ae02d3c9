#include "app/render/static_field_cache.h"

#include <cstring>

#include "backends/imgui_impl_opengl3.h"

#include "app/render/gl.h"

namespace fieldlens::render {
namespace {

bool same_rect(const FieldBackground& a, const FieldBackground& b) {
  return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1 &&
         a.heatmap_framebuffer == b.heatmap_framebuffer && a.heatmap_generation == b.heatmap_generation &&
         a.pitch_transparent == b.pitch_transparent;
}

template <typename T>
bool same_bytes(const std::vector<T>& kept, const ImVector<T>& now) {
  return kept.size() == static_cast<std::size_t>(now.Size) &&
         (kept.empty() || std::memcmp(kept.data(), now.Data, kept.size() * sizeof(T)) == 0);
}

}  // namespace

StaticFieldCache::~StaticFieldCache() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
}

bool StaticFieldCache::same_as_cached(const FieldBackground& background, const ImDrawList& list, int fb_w,
                                      int fb_h, float scale) const {
  if (!valid_ || fb_w != width_ || fb_h != height_ || scale != scale_ || !same_rect(background, background_))
    return false;
  if (!same_bytes(vertices_, list.VtxBuffer) || !same_bytes(indices_, list.IdxBuffer)) return false;
  if (clips_.size() != static_cast<std::size_t>(list.CmdBuffer.Size)) return false;
  for (int i = 0; i < list.CmdBuffer.Size; ++i) {
    const ImVec4& a = clips_[static_cast<std::size_t>(i)];
    const ImVec4& b = list.CmdBuffer[i].ClipRect;
    if (a.x != b.x || a.y != b.y || a.z != b.z || a.w != b.w) return false;
  }
  return true;
}

void StaticFieldCache::remember(const FieldBackground& background, const ImDrawList& list, int fb_w, int fb_h,
                                float scale) {
  width_ = fb_w;
  height_ = fb_h;
  scale_ = scale;
  background_ = background;
  vertices_.assign(list.VtxBuffer.begin(), list.VtxBuffer.end());
  indices_.assign(list.IdxBuffer.begin(), list.IdxBuffer.end());
  clips_.clear();
  for (const ImDrawCmd& cmd : list.CmdBuffer) clips_.push_back(cmd.ClipRect);
  valid_ = true;
}

void StaticFieldCache::draw(const FieldBackground& background, const ImDrawList& pitch_lines, ImVec2 display_size,
                            int fb_w, int fb_h, float scale) {
  if (fb_w <= 0 || fb_h <= 0) return;
  GLint target = 0, read = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
  if (!same_as_cached(background, pitch_lines, fb_w, fb_h, scale)) {
    if (!fbo_) glGenFramebuffers(1, &fbo_);
    if (!texture_ || fb_w != width_ || fb_h != height_) {
      if (!texture_) glGenTextures(1, &texture_);
      GLint bound = 0;
      glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, fb_w, fb_h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
      glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, fb_w, fb_h);
    clear_field_background(background, fb_h, scale);
    // The lines' list alone, rendered exactly as ImGui renders its own lists.
    ImDrawList* lists[] = {const_cast<ImDrawList*>(&pitch_lines)};
    ImDrawData data;
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.TotalVtxCount = pitch_lines.VtxBuffer.Size;
    data.TotalIdxCount = pitch_lines.IdxBuffer.Size;
    data.DisplayPos = ImVec2(0, 0);
    data.DisplaySize = display_size;
    data.FramebufferScale = ImVec2(scale, scale);
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    remember(background, pitch_lines, fb_w, fb_h, scale);
    ++redraws_;
  }
  // Into an RGBA8 FBO (headless) llvmpipe copies the texture; into an X window's back buffer
  // it runs a blit shader over every pixel, dearer than what it saves (see the header).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(0, 0, fb_w, fb_h, 0, 0, fb_w, fb_h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
  glViewport(0, 0, fb_w, fb_h);
}

}  // namespace fieldlens::render
