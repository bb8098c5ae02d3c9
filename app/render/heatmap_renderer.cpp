#include "app/render/heatmap_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fieldlens::render {
namespace {

// Restores the framebuffer, viewport and program bindings when a pass is done, so the
// heatmap can be refreshed in the middle of building a frame.
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture_);
    blend_ = glIsEnabled(GL_BLEND);
    scissor_ = glIsEnabled(GL_SCISSOR_TEST);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(fbo_));
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    glUseProgram(static_cast<GLuint>(program_));
    glBindVertexArray(static_cast<GLuint>(vao_));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture_));
    if (blend_) glEnable(GL_BLEND); else glDisable(GL_BLEND);
    if (scissor_) glEnable(GL_SCISSOR_TEST); else glDisable(GL_SCISSOR_TEST);
  }

 private:
  GLint fbo_ = 0, program_ = 0, vao_ = 0, texture_ = 0;
  GLint viewport_[4] = {};
  GLboolean blend_ = GL_FALSE, scissor_ = GL_FALSE;
};

GLuint make_program(const char* fragment_name) {
  std::string error;
  const GLuint program =
      link_program(shader_source("fullscreen.vert"), shader_source(fragment_name), error);
  if (!program) throw std::runtime_error(std::string("shaders/") + fragment_name + ": " + error);
  return program;
}

GLuint make_target(GLenum internal_format, GLenum format, GLenum type, int w, int h, GLuint& fbo) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("heatmap: framebuffer incomplete");
  return texture;
}

}  // namespace

HeatmapRenderer::HeatmapRenderer() {
  GlStateGuard guard;
  value_program_ = make_program("heatmap.frag");
  colour_program_ = make_program("colormap.frag");
  glGenVertexArrays(1, &vao_);
}

HeatmapRenderer::~HeatmapRenderer() {
  glDeleteFramebuffers(1, &value_fbo_);
  glDeleteFramebuffers(1, &colour_fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(value_program_);
  glDeleteProgram(colour_program_);
}

void HeatmapRenderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  glDeleteFramebuffers(1, &value_fbo_);
  glDeleteFramebuffers(1, &colour_fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  value_texture_ = make_target(GL_R32F, GL_RED, GL_FLOAT, width, height, value_fbo_);
  colour_texture_ = make_target(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height, colour_fbo_);
  width_ = width;
  height_ = height;
}

bool HeatmapRenderer::update(const HeatmapInputs& in) {
  if (have_last_ && in == last_) return false;
  GlStateGuard guard;
  const double cell = in.cell > 0 ? in.cell : kHeatmapCell;
  const int w = std::clamp(static_cast<int>(std::lround(in.pitch_length / cell)), 1, 4096);
  const int h = std::clamp(static_cast<int>(std::lround(in.pitch_width / cell)), 1, 4096);
  resize(w, h);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(vao_);
  glViewport(0, 0, w, h);

  // Pass 1: S per texel.
  glBindFramebuffer(GL_FRAMEBUFFER, value_fbo_);
  const GLuint p = value_program_;
  glUseProgram(p);
  glUniform2f(glGetUniformLocation(p, "u_origin"), static_cast<float>(-in.pitch_length / 2),
              static_cast<float>(-in.pitch_width / 2));
  glUniform2f(glGetUniformLocation(p, "u_cell"), static_cast<float>(in.pitch_length / w),
              static_cast<float>(in.pitch_width / h));
  glUniform1f(glGetUniformLocation(p, "u_goal_x"), static_cast<float>(in.goal_x));
  glUniform2f(glGetUniformLocation(p, "u_post1"), static_cast<float>(in.post1.x()), static_cast<float>(in.post1.y()));
  glUniform2f(glGetUniformLocation(p, "u_post2"), static_cast<float>(in.post2.x()), static_cast<float>(in.post2.y()));
  glUniform1f(glGetUniformLocation(p, "u_d_unit"), static_cast<float>(in.d_unit));
  glUniform1f(glGetUniformLocation(p, "u_f"), static_cast<float>(in.f));
  glUniform1f(glGetUniformLocation(p, "u_f_max"), static_cast<float>(in.f_max));
  glUniform1f(glGetUniformLocation(p, "u_press_radius"), static_cast<float>(in.press_radius));
  glUniform1i(glGetUniformLocation(p, "u_count_triangle"), in.count_triangle ? 1 : 0);
  glUniform1i(glGetUniformLocation(p, "u_count_press"), in.count_press ? 1 : 0);
  const int n = static_cast<int>(std::min<std::size_t>(in.opponents.size(), 11));
  float opponents[22] = {};
  for (int i = 0; i < n; ++i) {
    opponents[2 * i] = static_cast<float>(in.opponents[static_cast<std::size_t>(i)].x());
    opponents[2 * i + 1] = static_cast<float>(in.opponents[static_cast<std::size_t>(i)].y());
  }
  glUniform1i(glGetUniformLocation(p, "u_opponent_count"), n);
  glUniform2fv(glGetUniformLocation(p, "u_opponents"), 11, opponents);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // Pass 2: colour.
  glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo_);
  glUseProgram(colour_program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, value_texture_);
  glUniform1i(glGetUniformLocation(colour_program_, "u_values"), 0);
  glUniform1f(glGetUniformLocation(colour_program_, "u_log_min"), kHeatmapLogMin);
  glUniform1f(glGetUniformLocation(colour_program_, "u_opacity"), 0.85f);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  last_ = in;
  have_last_ = true;
  ++render_count_;
  return true;
}

std::vector<float> HeatmapRenderer::read_values() const {
  std::vector<float> values(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  if (values.empty()) return values;
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, value_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, values.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return values;
}

}  // namespace fieldlens::render
