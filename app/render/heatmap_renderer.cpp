#include "app/render/heatmap_renderer.h"

#include "app/render/gl_state_guard.h"
#include "app/render/heatmap_changes.h"
#include "app/render/render_target.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldlens::render {

HeatmapRenderer::HeatmapRenderer() {
  GlStateGuard guard;
  program_ = link_embedded_program("fullscreen.vert", "heatmap_colour.frag", "colormap.glsl");
  log_scale_ = glGetUniformLocation(program_, "u_log_scale");
  log_min_ = glGetUniformLocation(program_, "u_log_min");
  opacity_ = glGetUniformLocation(program_, "u_opacity");
  composite_program_ = link_embedded_program("pitch_quad.vert", "heatmap_composite.frag");
  composite_uv_min_ = glGetUniformLocation(composite_program_, "u_uv_min");
  composite_uv_max_ = glGetUniformLocation(composite_program_, "u_uv_max");
  // What never changes is set once: a program keeps its uniforms.
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "u_values"), 0);
  glUniform1f(log_min_, kHeatmapLogMin);
  glUniform3f(glGetUniformLocation(program_, "u_grass"), kFieldGrass[0], kFieldGrass[1], kFieldGrass[2]);
  glUseProgram(composite_program_);
  glUniform1i(glGetUniformLocation(composite_program_, "u_colours"), 0);
  glGenVertexArrays(1, &vao_);
}

HeatmapRenderer::~HeatmapRenderer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteFramebuffers(1, &value_fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
  glDeleteProgram(composite_program_);
}

namespace {
GLuint framebuffer_of(GLuint texture) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("heatmap: framebuffer incomplete");
  return fbo;
}
}  // namespace

void HeatmapRenderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  glDeleteFramebuffers(1, &fbo_);
  glDeleteFramebuffers(1, &value_fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  value_texture_ = make_texture(GL_R32F, GL_RED, GL_FLOAT, width, height);
  // Read one texel per fragment (texelFetch): no filtering wanted.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  colour_texture_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  value_fbo_ = framebuffer_of(value_texture_);
  fbo_ = framebuffer_of(colour_texture_);
  width_ = width;
  height_ = height;
}

// The grid is column-major (one x contiguous); GL wants rows of x, row 0 at the lowest y.
void HeatmapRenderer::upload_values(const Eigen::ArrayXXf& values) {
  const auto rows = static_cast<std::size_t>(values.rows()), columns = static_cast<std::size_t>(values.cols());
  upload_.resize(rows * columns);
  Eigen::Map<Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      upload_.data(), values.rows(), values.cols()) = values;
  glBindTexture(GL_TEXTURE_2D, value_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, static_cast<GLsizei>(columns), static_cast<GLsizei>(rows), GL_RED,
                  GL_FLOAT, upload_.data());
}

bool HeatmapRenderer::update(const HeatmapInputs& in) {
  if (have_last_ && in == last_) return false;
  GlStateGuard guard;
  const double cell = in.cell > 0 ? in.cell : kHeatmapCell;
  const int w = std::clamp(static_cast<int>(std::lround(in.pitch_length / cell)), 1, 4096);
  const int h = std::clamp(static_cast<int>(std::lround(in.pitch_width / cell)), 1, 4096);
  const bool same_picture = have_last_ && w == width_ && h == height_ && in.log_scale == last_.log_scale &&
                            in.opacity == last_.opacity;
  resize(w, h);
  glActiveTexture(GL_TEXTURE0);
  std::swap(previous_upload_, upload_);
  upload_values(values_.compute(in, w, h));
  changes_ = same_picture ? std::make_shared<const std::vector<TexelRect>>(
                                changed_texel_blocks(previous_upload_, upload_, w, h))
                          : nullptr;
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(vao_);
  glViewport(0, 0, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glUseProgram(program_);
  glUniform1i(log_scale_, in.log_scale ? 1 : 0);
  glUniform1f(opacity_, static_cast<float>(in.opacity));
  glBindTexture(GL_TEXTURE_2D, value_texture_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  last_ = in;
  have_last_ = true;
  ++render_count_;
  return true;
}

void HeatmapRenderer::compose(const FieldBackground& bg, const ScreenRect& pitch, bool swapped) {
  const auto rect = composite_.stale(bg, pitch, swapped, render_count_);
  if (!rect) return;
  GlStateGuard guard;
  composite_.remake_for(*rect);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, composite_.framebuffer());
  glViewport(0, 0, composite_.width(), composite_.height());
  draw_over_pitch(static_cast<float>(rect->x0), static_cast<float>(rect->y0), static_cast<float>(rect->x1),
                  static_cast<float>(rect->y1), pitch, swapped);
}

void HeatmapRenderer::compose_under(const FieldBackground& bg, const ScreenRect& pitch, bool swapped, int fb_height,
                                    float scale) {
  const auto [x0, y0, x1, y1] = pitch_pixels(bg, scale);
  if (x1 <= x0 || y1 <= y0 || render_count_ == 0) return;
  GlStateGuard guard;
  // Under what is there: the cache drew its layers with ImGui's blending onto a transparent
  // pitch, so its pixels are premultiplied and their alpha is what they cover; "destination
  // over" gives the pixels of those layers drawn over the heatmap. The blend reads the
  // framebuffer, dearer than nothing but cheaper on llvmpipe than a second texture read.
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  glDisable(GL_SCISSOR_TEST);
  // The viewport is the pitch rectangle (clipped to the view), so the one triangle shades only its pixels.
  glViewport(x0, fb_height - y1, x1 - x0, y1 - y0);
  draw_over_pitch(static_cast<float>(x0) / scale, static_cast<float>(y0) / scale, static_cast<float>(x1) / scale,
                  static_cast<float>(y1) / scale, pitch, swapped);
  glBlendFunc(GL_ONE, GL_ZERO);  // GL's default; the guard restores only whether blending is on
}

bool HeatmapRenderer::draw_direct(const FieldBackground& bg, int fb_height, float scale) const {
  const auto [x0, y0, x1, y1] = pitch_pixels(bg, scale);
  if (x1 <= x0 || y1 <= y0 || render_count_ == 0) return false;
  GlStateGuard guard;
  glDisable(GL_BLEND);
  glViewport(x0, fb_height - y1, x1 - x0, y1 - y0);
  draw_over_pitch(static_cast<float>(x0) / scale, static_cast<float>(y0) / scale, static_cast<float>(x1) / scale,
                  static_cast<float>(y1) / scale, bg.heatmap_pitch, bg.heatmap_swapped);
  return true;
}

void HeatmapRenderer::draw_over_pitch(float left, float top, float right, float bottom, const ScreenRect& pitch,
                                      bool swapped) const {
  // The texture coordinates of the viewport's corners (bottom-left, top-right): where the
  // screen point lies in the whole pitch, which the camera may have turned round.
  const float w = std::max(1.0f, pitch.x1 - pitch.x0), h = std::max(1.0f, pitch.y1 - pitch.y0);
  float u0 = (left - pitch.x0) / w, u1 = (right - pitch.x0) / w;
  float v0 = (bottom - pitch.y0) / h, v1 = (top - pitch.y0) / h;
  if (swapped) {
    u0 = 1 - u0;
    u1 = 1 - u1;
    v0 = 1 - v0;
    v1 = 1 - v1;
  }
  glUseProgram(composite_program_);
  glBindVertexArray(vao_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_texture_);
  glUniform2f(composite_uv_min_, u0, v0);
  glUniform2f(composite_uv_max_, u1, v1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

std::vector<float> HeatmapRenderer::read_values() const {
  std::vector<float> values(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  if (values.empty()) return values;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, value_fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, values.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return values;
}

}  // namespace fieldlens::render
