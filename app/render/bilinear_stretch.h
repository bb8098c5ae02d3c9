#pragma once
// A small RGBA8 image stretched over a larger one with GL_LINEAR's arithmetic (clamp to edge),
// on the CPU. llvmpipe pays ~3 ns a pixel for a linear-filtered texture read, so pitch control's
// field-resolution colours (263 x 170 while playing) are stretched to the pitch's screen size here
// in about a third of that, and uploaded for the same-size copy that replaces the grass clear.
#include <cstdint>
#include <vector>

namespace fieldlens::render {

struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, 4 bytes a pixel, row 0 first
};

// The texture coordinates of the output's first and last edges: output pixel (i, j)'s centre
// samples (u0 + (i + 0.5) / width * (u1 - u0), v0 + (j + 0.5) / height * (v1 - v0)), u1 < u0 (or
// v1 < v0) mirrors. The output is resized to width x height.
void stretch_bilinear(const Rgba8Image& source, float u0, float v0, float u1, float v1, int width, int height,
                      Rgba8Image& out);

}  // namespace fieldlens::render
