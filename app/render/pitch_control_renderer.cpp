#include "app/render/pitch_control_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "app/render/gl_state_guard.h"
#include "app/render/render_target.h"
#include "model/contour_lines.h"
#include "model/control_grid.h"

namespace fieldlens::render {
namespace {

void set_colour(GLint location, const Rgb& c) { glUniform3f(location, c.r, c.g, c.b); }

}  // namespace

ControlSource control_source_for_current_context() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string name = renderer ? renderer : "";
  for (const char* software : {"llvmpipe", "softpipe", "swrast"})
    if (name.find(software) != std::string::npos) return ControlSource::CpuGrid;
  return ControlSource::Shader;
}

PitchControlRenderer::PitchControlRenderer(ControlSource source) : source_(source) {
  if (source_ == ControlSource::CpuGrid) return;
  GlStateGuard guard;
  program_ = link_embedded_program("fullscreen.vert", "pitch_control.frag");
  for (const char* name : {"u_origin", "u_cell", "u_motion", "u_body", "u_run", "u_inverse", "u_pitch_control",
                           "u_attacking", "u_scale", "u_never", "u_level", "u_gain", "u_near_above",
                           "u_far_above", "u_near_below", "u_far_below"})
    uniforms_.push_back(glGetUniformLocation(program_, name));
  glGenVertexArrays(1, &vao_);
}

PitchControlRenderer::~PitchControlRenderer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void PitchControlRenderer::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &value_texture_);
  glDeleteTextures(1, &colour_texture_);
  value_texture_ = make_texture(GL_R32F, GL_RED, GL_FLOAT, width, height);
  colour_texture_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, value_texture_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, colour_texture_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("pitch control: framebuffer incomplete");
  width_ = width;
  height_ = height;
}

void PitchControlRenderer::set_uniforms(const PitchControlInputs& in, int w, int h) const {
  const auto u = [&](Uniform which) { return uniforms_[static_cast<std::size_t>(which)]; };
  const auto f = [](double v) { return static_cast<float>(v); };
  glUniform2f(u(Uniform::Origin), f(-in.pitch_length / 2), f(-in.pitch_width / 2));
  glUniform2f(u(Uniform::Cell), f(in.pitch_length / w), f(in.pitch_width / h));
  const std::size_t n = std::min<std::size_t>(in.runners.size(), 22);
  float motion[88] = {}, body[88] = {}, run[88] = {}, inverse[88] = {};
  for (std::size_t i = 0; i < 22; ++i) {
    model::Runner r;  // an empty slot: 10 km away, there after kNeverCycles
    r.position = {1e4, 1e4};
    if (i < n) r = in.runners[i].runner;
    const double rad = r.body_deg * std::acos(-1.0) / 180.0;  // cos / sin in double, as the model takes them
    const float m[4] = {f(r.position.x()), f(r.position.y()), f(r.velocity.x()), f(r.velocity.y())};
    const float b[4] = {f(std::cos(rad)), f(std::sin(rad)), f(r.reach),
                        i < n && in.runners[i].player.side == model::Side::Left ? 1.0f : -1.0f};
    // Divisions by a uniform are multiplications by its inverse, worked out once here.
    const double deg_per_rad = 180.0 / std::acos(-1.0);
    const float k[4] = {f(r.accel), f(r.run_speed), f(r.decay > 0 ? std::log2(r.decay) : -1e30),
                        f(r.turn_rate > 1e-9 ? deg_per_rad / r.turn_rate : 0.0)};
    const float v[4] = {f(1.0 / r.accel), f(1.0 / r.run_speed), f(r.reach * r.reach), 0.0f};
    std::copy(m, m + 4, motion + 4 * i);
    std::copy(b, b + 4, body + 4 * i);
    std::copy(k, k + 4, run + 4 * i);
    std::copy(v, v + 4, inverse + 4 * i);
  }
  glUniform4fv(u(Uniform::Motion), 22, motion);
  glUniform4fv(u(Uniform::Body), 22, body);
  glUniform4fv(u(Uniform::Run), 22, run);
  glUniform4fv(u(Uniform::Inverse), 22, inverse);
  glUniform1i(u(Uniform::PitchControl), in.field == ControlField::PitchControl ? 1 : 0);
  glUniform1f(u(Uniform::Attacking), in.attacking == model::Side::Left ? 1.0f : -1.0f);
  glUniform1f(u(Uniform::Scale), f(in.scale));
  glUniform1f(u(Uniform::Never), f(model::kNeverCycles));
  const ControlColours colours = control_colours(in.field, in.opacity);
  glUniform1f(u(Uniform::Level), f(colours.level));
  glUniform1f(u(Uniform::Gain), f(colours.gain));
  set_colour(u(Uniform::NearAbove), colours.near_above);
  set_colour(u(Uniform::FarAbove), colours.far_above);
  set_colour(u(Uniform::NearBelow), colours.near_below);
  set_colour(u(Uniform::FarBelow), colours.far_below);
}

bool PitchControlRenderer::update(const PitchControlInputs& in) {
  if (have_last_ && in == last_) return false;
  const double cell = in.cell > 0 ? in.cell : 0.1;
  const int w = std::clamp(static_cast<int>(std::lround(in.pitch_length / cell)), 1, 4096);
  const int h = std::clamp(static_cast<int>(std::lround(in.pitch_width / cell)), 1, 4096);
  if (source_ == ControlSource::CpuGrid)
    compute_on_cpu(in, w, h);
  else
    render_in_shader(in, w, h);
  width_ = w;
  height_ = h;
  Eigen::ArrayXXf grid(h, w);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) grid(j, i) = values_[static_cast<std::size_t>(j) * w + i];
  const model::GridSpec spec{w, h, -in.pitch_length / 2, in.pitch_length / 2, -in.pitch_width / 2, in.pitch_width / 2};
  boundary_ = join_contour_segments(model::contour_segments(grid, spec, control_colours(in.field, in.opacity).level));
  last_ = in;
  have_last_ = true;
  ++render_count_;
  return true;
}

void PitchControlRenderer::render_in_shader(const PitchControlInputs& in, int w, int h) {
  GlStateGuard guard;
  resize(w, h);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(vao_);
  glViewport(0, 0, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const GLenum targets[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, targets);
  glUseProgram(program_);
  set_uniforms(in, w, h);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  const GLenum first = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(1, &first);
  // Reading back waits for this pass only.
  values_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  colours_.width = w;
  colours_.height = h;
  colours_.pixels.resize(values_.size() * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, values_.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, colours_.pixels.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
}

void PitchControlRenderer::compute_on_cpu(const PitchControlInputs& in, int w, int h) {
  model::ControlGridRequest q;
  q.pitch_length = in.pitch_length;
  q.pitch_width = in.pitch_width;
  q.width = w;
  q.height = h;
  q.value = in.field == ControlField::Dominance ? model::ControlValue::Margin : model::ControlValue::Probability;
  q.attacking = in.attacking;
  q.scale = in.scale;
  model::control_grid(in.runners, q, values_);
  // The shader's colouring (control_colour), in float, to 8 bits as GL rounds a normalised value.
  const ControlColours c = control_colours(in.field, in.opacity);
  const auto level = static_cast<float>(c.level), gain = static_cast<float>(c.gain);
  colours_.width = w;
  colours_.height = h;
  colours_.pixels.resize(values_.size() * 4);
  std::uint8_t* out = colours_.pixels.data();
  const auto byte = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  for (const float v : values_) {
    const float x = v - level;
    const float t = std::clamp(std::abs(x) * gain, 0.0f, 1.0f);
    const Rgb& near = x > 0 ? c.near_above : c.near_below;
    const Rgb& far = x > 0 ? c.far_above : c.far_below;
    out[0] = byte(near.r + (far.r - near.r) * t);
    out[1] = byte(near.g + (far.g - near.g) * t);
    out[2] = byte(near.b + (far.b - near.b) * t);
    out[3] = 255;
    out += 4;
  }
}

void PitchControlRenderer::compose(const FieldBackground& bg, const ScreenRect& pitch, bool swapped) {
  const auto rect = composite_.stale(bg, pitch, swapped, render_count_);
  if (!rect) return;
  GlStateGuard guard;
  composite_.remake_for(*rect);
  // The texture coordinates of the composite's edges (bottom-left, top-right) in the whole
  // pitch, which the camera may have turned round.
  const float pw = std::max(1.0f, pitch.x1 - pitch.x0), ph = std::max(1.0f, pitch.y1 - pitch.y0);
  float u0 = (static_cast<float>(rect->x0) - pitch.x0) / pw, u1 = (static_cast<float>(rect->x1) - pitch.x0) / pw;
  float v0 = (static_cast<float>(rect->y1) - pitch.y0) / ph, v1 = (static_cast<float>(rect->y0) - pitch.y0) / ph;
  if (swapped) {
    u0 = 1 - u0;
    u1 = 1 - u1;
    v0 = 1 - v0;
    v1 = 1 - v1;
  }
  stretch_bilinear(colours_, u0, v0, u1, v1, composite_.width(), composite_.height(), stretched_);
  glBindTexture(GL_TEXTURE_2D, composite_.texture());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, composite_.width(), composite_.height(), GL_RGBA, GL_UNSIGNED_BYTE,
                  stretched_.pixels.data());
}

}  // namespace fieldlens::render
