#include "app/headless/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>

namespace fieldlens::headless {

bool write_png(const std::string& path, const Image& image, std::string& error) {
  if (image.empty()) {
    error = "no pixels to write";
    return false;
  }
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
    error = "cannot write PNG " + path;
    return false;
  }
  return true;
}

bool read_png(const std::string& path, Image& image, std::string& error) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    error = "cannot read PNG " + path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "?");
    return false;
  }
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return true;
}

ImageDiff compare_images(const Image& expected, const Image& actual, int tolerance) {
  ImageDiff diff;
  if (expected.width != actual.width || expected.height != actual.height) {
    diff.differing = static_cast<long>(std::max(expected.width * expected.height, actual.width * actual.height));
    diff.max_channel_diff = 255;
    return diff;
  }
  diff.visual = expected;
  for (std::size_t i = 0; i + 3 < expected.rgba.size(); i += 4) {
    int worst = 0;
    for (std::size_t k = 0; k < 4; ++k)
      worst = std::max(worst, std::abs(int(expected.rgba[i + k]) - int(actual.rgba[i + k])));
    diff.max_channel_diff = std::max(diff.max_channel_diff, worst);
    std::uint8_t* v = &diff.visual.rgba[i];
    if (worst > tolerance) {
      ++diff.differing;
      v[0] = 255; v[1] = 0; v[2] = 0; v[3] = 255;
    } else {
      v[0] = static_cast<std::uint8_t>(v[0] / 4); v[1] = static_cast<std::uint8_t>(v[1] / 4);
      v[2] = static_cast<std::uint8_t>(v[2] / 4); v[3] = 255;
    }
  }
  return diff;
}

}  // namespace fieldlens::headless
