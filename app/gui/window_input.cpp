#include "app/gui/window_input.h"

#include <cfloat>

#include "imgui.h"

namespace fieldlens::gui {

static_assert(kMouseButtons == ImGuiMouseButton_COUNT);
static_assert(kMouseButtons <= IM_ARRAYSIZE(ImGuiIO::MouseDown));

bool update_io(WindowInput& input, double now_s, ImGuiIO& io) {
  io.DisplaySize = ImVec2(static_cast<float>(input.window_width), static_cast<float>(input.window_height));
  if (input.window_width > 0 && input.window_height > 0)
    io.DisplayFramebufferScale = ImVec2(static_cast<float>(input.framebuffer_width) / static_cast<float>(input.window_width),
                                        static_cast<float>(input.framebuffer_height) / static_cast<float>(input.window_height));
  io.DeltaTime = input.last_frame_s >= 0 && now_s > input.last_frame_s ? static_cast<float>(now_s - input.last_frame_s)
                                                                       : 1.0f / 60.0f;
  input.last_frame_s = now_s;

  bool any_held = false, release_pending = false;
  for (int i = 0; i < kMouseButtons; ++i) {
    io.MouseDown[i] = input.pressed[i] || input.held[i];
    release_pending = release_pending || (input.pressed[i] && !input.held[i]);
    any_held = any_held || input.held[i];
    input.pressed[i] = false;
  }
  const bool known = input.cursor_inside || (input.focused && any_held);
  io.MousePos = known ? ImVec2(static_cast<float>(input.cursor_x), static_cast<float>(input.cursor_y))
                      : ImVec2(-FLT_MAX, -FLT_MAX);
  return release_pending;
}

}  // namespace fieldlens::gui
