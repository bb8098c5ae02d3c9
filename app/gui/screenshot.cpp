#include "app/gui/screenshot.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "app/headless/image.h"
#include "app/render/gl.h"

namespace fieldlens::gui {
namespace {

headless::Image read_back_buffer(int w, int h) {
  headless::Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    auto* a = image.rgba.data() + static_cast<std::size_t>(y) * row;
    auto* b = image.rgba.data() + static_cast<std::size_t>(h - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

}  // namespace

bool save_back_buffer(const std::string& path, int width, int height, std::string& error) {
  return headless::write_png(path, read_back_buffer(width, height), error);
}

}  // namespace fieldlens::gui
