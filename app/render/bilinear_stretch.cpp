#include "app/render/bilinear_stretch.h"

#include <algorithm>
#include <cmath>

namespace fieldlens::render {
namespace {

// Per output column (or row): the two source texels it lies between and the weight of the second.
struct Tap {
  int a = 0, b = 0;
  float t = 0;
};

std::vector<Tap> taps(int source_size, float c0, float c1, int size) {
  std::vector<Tap> out(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    const float c = (c0 + (static_cast<float>(i) + 0.5f) / static_cast<float>(size) * (c1 - c0)) *
                        static_cast<float>(source_size) - 0.5f;
    const float f = std::floor(c);
    const int k = static_cast<int>(f);
    out[static_cast<std::size_t>(i)] = {std::clamp(k, 0, source_size - 1), std::clamp(k + 1, 0, source_size - 1), c - f};
  }
  return out;
}

}  // namespace

void stretch_bilinear(const Rgba8Image& source, float u0, float v0, float u1, float v1, int width, int height,
                      Rgba8Image& out) {
  out.width = std::max(0, width);
  out.height = std::max(0, height);
  out.pixels.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4);
  if (source.width <= 0 || source.height <= 0 || out.pixels.empty()) return;
  const std::vector<Tap> columns = taps(source.width, u0, u1, out.width);
  const std::vector<Tap> rows = taps(source.height, v0, v1, out.height);
  // Along the rows first, every source row at the output's width (85 rows while playing), then
  // each output row as the blend of two of those: a straight loop over bytes that vectorises.
  const std::size_t stride = static_cast<std::size_t>(out.width) * 4;
  std::vector<std::uint8_t> wide(static_cast<std::size_t>(source.height) * stride);
  for (int r = 0; r < source.height; ++r) {
    const std::uint8_t* src = source.pixels.data() + static_cast<std::size_t>(r) * source.width * 4;
    std::uint8_t* dst = wide.data() + static_cast<std::size_t>(r) * stride;
    for (const Tap& column : columns) {
      const std::uint8_t* p = src + static_cast<std::size_t>(column.a) * 4;
      const std::uint8_t* q = src + static_cast<std::size_t>(column.b) * 4;
      for (int c = 0; c < 4; ++c) *dst++ = static_cast<std::uint8_t>(p[c] + (q[c] - p[c]) * column.t + 0.5f);
    }
  }
  std::uint8_t* dst = out.pixels.data();
  for (const Tap& row : rows) {
    const std::uint8_t* a = wide.data() + static_cast<std::size_t>(row.a) * stride;
    const std::uint8_t* b = wide.data() + static_cast<std::size_t>(row.b) * stride;
    const unsigned t = static_cast<unsigned>(std::lround(row.t * 256)), s = 256 - t;
    for (std::size_t k = 0; k < stride; ++k)
      dst[k] = static_cast<std::uint8_t>((a[k] * s + b[k] * t + 128) >> 8);
    dst += stride;
  }
}

}  // namespace fieldlens::render
