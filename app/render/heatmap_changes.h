#pragma once
// Which of the heatmap's texels changed between two renders, and where those texels reach on
// screen: while playing, a show moves only some players, and the field changes near them, so
// the window redraws those parts of the pitch instead of all of it. Pure logic: no GL.
#include <vector>

#include "app/render/field_layers.h"

namespace fieldlens::render {

// Blocks of `block` x `block` texels (row-major values, `width` x `height`) with any value
// bitwise different, a row's consecutive blocks as one rectangle. A texel's colour is a
// function of its value alone (shaders/heatmap_colour.frag), so the others look the same.
std::vector<TexelRect> changed_texel_blocks(const std::vector<float>& before, const std::vector<float>& after,
                                            int width, int height, int block = 8);

// The framebuffer pixels that texels `t` of `background`'s directly drawn heatmap can colour:
// its texture is filtered linearly, so a pixel reads its texel's neighbours too (one texel
// more each side), clipped to the drawn pitch.
PixelRect texels_on_screen(const FieldBackground& background, const TexelRect& t);

}  // namespace fieldlens::render
