#pragma once
// The textures and framebuffers the offscreen passes (heatmap, pitch control) draw into.
#include "app/render/gl.h"

namespace fieldlens::render {

// A w x h texture, linear filtered and clamped at its edges, its contents undefined.
GLuint make_texture(GLenum internal_format, GLenum format, GLenum type, int w, int h);

// `texture` remade as an RGBA8 w x h texture and `fbo` drawing into it (the old ones deleted);
// throws, naming `what`, when the framebuffer is not complete.
void remake_colour_target(GLuint& fbo, GLuint& texture, int w, int h, const char* what);

}  // namespace fieldlens::render
