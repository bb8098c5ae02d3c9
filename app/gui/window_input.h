#pragma once
// What the window's GLFW callbacks have told us about its size, focus and the mouse, and how
// that becomes ImGui's per-frame input: ImGui_ImplGlfw_NewFrame's display, time and mouse
// part without asking the X server (its glfwGet* calls are a round trip each, every frame).
// Pure: no GLFW here (app/gui/glfw_input.h keeps it up to date).
#include <array>

struct ImGuiIO;

namespace fieldlens::gui {

constexpr int kMouseButtons = 5;  // ImGuiMouseButton_COUNT

struct WindowInput {
  int window_width = 0, window_height = 0;            // screen coordinates
  int framebuffer_width = 0, framebuffer_height = 0;  // pixels
  bool focused = false;
  bool cursor_inside = false;
  double cursor_x = 0, cursor_y = 0;  // the last position reported, window coordinates
  std::array<bool, kMouseButtons> held{};
  std::array<bool, kMouseButtons> pressed{};  // went down since the last frame (maybe up again)
  double last_frame_s = -1;                   // < 0: no frame yet
};

// Fills io.DisplaySize, DisplayFramebufferScale (kept while minimised), DeltaTime, MousePos
// and MouseDown for the frame at `now_s`, as ImGui's GLFW backend does: a press since the last
// frame counts as held this frame, so a click shorter than a frame is not lost; the position
// is known while the cursor is inside the window or the window is focused and a button is
// held (a drag that left it), else -FLT_MAX. Clears the presses. Returns true when a press was
// shown held although the button is up again: the next frame must come to show the release.
bool update_io(WindowInput& input, double now_s, ImGuiIO& io);

}  // namespace fieldlens::gui
