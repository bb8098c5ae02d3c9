#pragma once
// Our own GL calls: GLVND prototypes (libOpenGL), no loader. See docs/toolchain.md section 3.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>
#include <string_view>

namespace fieldlens::render {

// Compiles and links a vertex + fragment program; on failure returns 0 and sets `error`.
GLuint link_program(std::string_view vertex_source, std::string_view fragment_source,
                    std::string& error);
// An embedded shader's text (shaders/NAME), or throws std::runtime_error naming it.
std::string_view shader_source(std::string_view name);
// The embedded shaders `vertex` and `fragment` linked, `appended` (e.g. colormap.glsl: GLSL has no
// #include) added to the fragment shader's text; throws std::runtime_error naming the files.
GLuint link_embedded_program(std::string_view vertex, std::string_view fragment, std::string_view appended = {});

}  // namespace fieldlens::render
