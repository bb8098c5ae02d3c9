#pragma once
// File > Save screenshot and FIELDLENS_SCREENSHOT_AT_EXIT: the window's back buffer as a PNG,
// read before the swap (GL_FRONT reads white on Xvfb, toolchain.md).
#include <string>

namespace fieldlens::gui {

// With the window's context current and the frame drawn; false and `error` when the PNG
// cannot be written.
bool save_back_buffer(const std::string& path, int width, int height, std::string& error);

}  // namespace fieldlens::gui
