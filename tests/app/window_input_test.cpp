// The window's per-frame ImGui input from what GLFW's callbacks reported (app/gui/window_input.h):
// display size and scale, time step, cursor and the "a press counts as held this frame" rule.
#include <gtest/gtest.h>

#include <cfloat>

#include "imgui.h"

#include "app/gui/window_input.h"

namespace fieldlens::gui {
namespace {

WindowInput window_1280x800() {
  WindowInput input;
  input.window_width = 1280;
  input.window_height = 800;
  input.framebuffer_width = 2560;
  input.framebuffer_height = 1600;
  input.focused = true;
  input.cursor_inside = true;
  input.cursor_x = 300.5;
  input.cursor_y = 200.25;
  return input;
}

TEST(WindowInput, SizesScaleAndTimeStep) {
  WindowInput input = window_1280x800();
  ImGuiIO io;
  update_io(input, 10.0, io);
  EXPECT_EQ(io.DisplaySize.x, 1280.0f);
  EXPECT_EQ(io.DisplaySize.y, 800.0f);
  EXPECT_EQ(io.DisplayFramebufferScale.x, 2.0f);
  EXPECT_EQ(io.DisplayFramebufferScale.y, 2.0f);
  EXPECT_FLOAT_EQ(io.DeltaTime, 1.0f / 60.0f);  // no frame before
  update_io(input, 10.25, io);
  EXPECT_FLOAT_EQ(io.DeltaTime, 0.25f);
  update_io(input, 10.25, io);  // the clock did not move: still a positive step, as ImGui needs
  EXPECT_GT(io.DeltaTime, 0.0f);

  // Minimised: no size, the scale of before is kept.
  input.window_width = input.window_height = input.framebuffer_width = input.framebuffer_height = 0;
  update_io(input, 11.0, io);
  EXPECT_EQ(io.DisplaySize.x, 0.0f);
  EXPECT_EQ(io.DisplayFramebufferScale.x, 2.0f);
}

TEST(WindowInput, CursorIsKnownInsideOrWhileDraggingOutsideTheFocusedWindow) {
  WindowInput input = window_1280x800();
  ImGuiIO io;
  update_io(input, 1.0, io);
  EXPECT_EQ(io.MousePos.x, 300.5f);
  EXPECT_EQ(io.MousePos.y, 200.25f);

  input.cursor_inside = false;
  update_io(input, 1.1, io);
  EXPECT_EQ(io.MousePos.x, -FLT_MAX);

  input.held[1] = true;  // a right-button drag that left the window goes on
  input.cursor_x = -40;
  update_io(input, 1.2, io);
  EXPECT_EQ(io.MousePos.x, -40.0f);

  input.focused = false;
  update_io(input, 1.3, io);
  EXPECT_EQ(io.MousePos.x, -FLT_MAX);
  EXPECT_EQ(io.MousePos.y, -FLT_MAX);
}

TEST(WindowInput, APressAndReleaseWithinOneFrameIsHeldForThatFrame) {
  WindowInput input = window_1280x800();
  ImGuiIO io;
  // Down and up again before the frame: held this frame, and the next frame must come.
  input.pressed[0] = true;
  input.held[0] = false;
  EXPECT_TRUE(update_io(input, 1.0, io));
  EXPECT_TRUE(io.MouseDown[0]);
  EXPECT_FALSE(io.MouseDown[1]);
  EXPECT_FALSE(input.pressed[0]);
  EXPECT_FALSE(update_io(input, 1.1, io));
  EXPECT_FALSE(io.MouseDown[0]);

  // Held across frames: down in each, no extra frame asked for.
  input.pressed[2] = input.held[2] = true;
  EXPECT_FALSE(update_io(input, 1.2, io));
  EXPECT_TRUE(io.MouseDown[2]);
  EXPECT_FALSE(update_io(input, 1.3, io));
  EXPECT_TRUE(io.MouseDown[2]);
  input.held[2] = false;
  update_io(input, 1.4, io);
  EXPECT_FALSE(io.MouseDown[2]);
}

}  // namespace
}  // namespace fieldlens::gui
