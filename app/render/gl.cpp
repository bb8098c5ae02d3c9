#include "app/render/heatmap_renderer.h"
#include "app/render/gl.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "app/embed/embedded_files.h"
#include "app/render/field_layers.h"

namespace fieldlens::render {
namespace {

GLuint compile(GLenum kind, std::string_view source, std::string& error) {
  const GLuint shader = glCreateShader(kind);
  const char* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint log_length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
    std::vector<char> log(static_cast<std::size_t>(log_length) + 1, '\0');
    glGetShaderInfoLog(shader, log_length, nullptr, log.data());
    error = log.data();
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

GLuint link_program(std::string_view vertex_source, std::string_view fragment_source,
                    std::string& error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, error);
  if (!vs) return 0;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, error);
  if (!fs) {
    glDeleteShader(vs);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error = log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

std::string_view shader_source(std::string_view name) {
  if (auto text = embedded::find(embedded::shaders(), name)) return *text;
  throw std::runtime_error("embedded shader not found: shaders/" + std::string(name));
}

bool copy_heatmap_composite(const FieldBackground& bg, int framebuffer_height, float scale) {
  if (bg.heatmap_direct) return bg.heatmap_direct->draw_direct(bg, framebuffer_height, scale);
  if (!bg.heatmap_framebuffer || bg.heatmap_width <= 0 || bg.heatmap_height <= 0) return false;
  const auto [x0, y0, x1, y1] = pitch_pixels(bg, scale);
  if (x1 <= x0 || y1 <= y0) return false;
  // Same size in the usual case (scale 1): llvmpipe turns this blit into a copy.
  GLint previous = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, bg.heatmap_framebuffer);
  const bool same_size = bg.heatmap_width == x1 - x0 && bg.heatmap_height == y1 - y0;
  glBlitFramebuffer(0, 0, bg.heatmap_width, bg.heatmap_height, x0, framebuffer_height - y1, x1,
                    framebuffer_height - y0, GL_COLOR_BUFFER_BIT, same_size ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous));
  return true;
}

void clear_field_background(const FieldBackground& bg, int framebuffer_height, float scale) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(kFieldMargin[0], kFieldMargin[1], kFieldMargin[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const auto [x0, y0, x1, y1] = pitch_pixels(bg, scale);
  if (x1 <= x0 || y1 <= y0) return;
  if (bg.pitch_transparent) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, framebuffer_height - y1, x1 - x0, y1 - y0);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    return;
  }
  if (copy_heatmap_composite(bg, framebuffer_height, scale)) return;
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, framebuffer_height - y1, x1 - x0, y1 - y0);
  glClearColor(kFieldGrass[0], kFieldGrass[1], kFieldGrass[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

GLuint link_embedded_program(std::string_view vertex, std::string_view fragment, std::string_view appended) {
  std::string source(shader_source(fragment));
  if (!appended.empty()) source += shader_source(appended);
  std::string error;
  const GLuint program = link_program(shader_source(vertex), source, error);
  if (!program) {
    std::string files = "shaders/" + std::string(vertex) + " + " + std::string(fragment);
    if (!appended.empty()) files += " + " + std::string(appended);
    throw std::runtime_error(files + ": " + error);
  }
  return program;
}

}  // namespace fieldlens::render
