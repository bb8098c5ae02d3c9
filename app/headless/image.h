#pragma once
// An RGBA8 picture, top row first, and PNG in/out (stb).
#include <cstdint>
#include <string>
#include <vector>

namespace fieldlens::headless {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 = top
  bool empty() const { return rgba.empty(); }
};

bool write_png(const std::string& path, const Image& image, std::string& error);
bool read_png(const std::string& path, Image& image, std::string& error);

struct ImageDiff {
  long differing = 0;     // pixels with some channel off by more than the tolerance
  int max_channel_diff = 0;
  Image visual;           // differing pixels red on a dimmed copy of `expected`
};
ImageDiff compare_images(const Image& expected, const Image& actual, int tolerance);

}  // namespace fieldlens::headless
