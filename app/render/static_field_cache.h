#pragma once
// The part of the field that does not move while a game plays (margin, grass, pitch lines),
// drawn once into a texture of the framebuffer's size and copied to the framebuffer each
// frame. On llvmpipe the grass (a scissored clear, i.e. a quad over ~600k pixels) and the
// pitch lines' long anti-aliased triangles cost ~2.5 ms of CPU a frame; the copy into an
// RGBA8 FBO (headless) is a memcpy. Into the GLX window's back buffer the same blit runs a
// shader over every pixel and costs more than it saves, so the window does not use it
// (FieldRenderer::use_static_field_cache; 94444cc:BENCHMARKS.md "App: frames"). The cache redraws itself whenever what it holds would look
// different: another framebuffer size, pitch rectangle or scale, or any vertex, index or clip
// rectangle of the pitch lines' draw list, so it is exact by construction (the same GL calls
// into a texture with the same pixels underneath).
#include <cstdint>
#include <vector>

#include "imgui.h"

#include "app/render/field_layers.h"

namespace fieldlens::render {

class StaticFieldCache {
 public:
  StaticFieldCache() = default;
  ~StaticFieldCache();
  StaticFieldCache(const StaticFieldCache&) = delete;
  StaticFieldCache& operator=(const StaticFieldCache&) = delete;

  // Into the bound draw framebuffer (fb_w x fb_h): what clear_field_background(background)
  // followed by rendering `pitch_lines` would give. Needs the current GL context and the
  // ImGui OpenGL3 backend initialised; `scale` is framebuffer pixels per ImGui pixel.
  void draw(const FieldBackground& background, const ImDrawList& pitch_lines, ImVec2 display_size,
            int fb_w, int fb_h, float scale);
  // How many times the texture was redrawn (tests: it stays put while only players move).
  int redraws() const { return redraws_; }

 private:
  bool same_as_cached(const FieldBackground& background, const ImDrawList& pitch_lines, int fb_w, int fb_h,
                      float scale) const;
  void remember(const FieldBackground& background, const ImDrawList& pitch_lines, int fb_w, int fb_h, float scale);

  unsigned fbo_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;  // of the texture
  // What the texture shows.
  FieldBackground background_{};
  float scale_ = 0;
  std::vector<ImDrawVert> vertices_;
  std::vector<ImDrawIdx> indices_;
  std::vector<ImVec4> clips_;
  bool valid_ = false;
  int redraws_ = 0;
};

}  // namespace fieldlens::render
