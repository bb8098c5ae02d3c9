#pragma once
// How the window draws and presents one frame. Mesa's software GLX (drisw) reads the window's
// size, and reallocates its back buffer and shared-memory image to it, only after a swap
// (glXSwapBuffers invalidates the drawable; glXCopySubBufferMESA does not). With only partial
// presents a resized window kept drawing into the old-size buffer: a grown one failed in
// XShmPutImage (BadValue), a shrunk one showed its frame shifted by the difference. So a frame
// at a new size is drawn whole after a swap (which shows the last frame again, unless the last
// present was a swap already) and presented by a swap; the frame after a swap is drawn whole
// too (GLX does not promise what a back buffer holds after a swap), and partial presents
// resume after it. Pure logic.
namespace fieldlens::gui {

struct FramebufferSize {
  int width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const FramebufferSize&) const = default;
};

// What the window last presented.
struct LastPresent {
  FramebufferSize size;  // empty before the first frame
  bool swapped = false;  // by a swap, not by copying rectangles
};

struct PresentPlan {
  bool draw = true;              // false: no pixels to draw into (minimised, or not mapped yet)
  bool full = false;             // draw everything
  bool revalidate_first = false; // swap before drawing, so that the driver takes the new size
  bool swap = false;             // present by swapping whole buffers, not by copying rectangles
  bool new_size = false;         // the first frame presented at this size
};

// `now` is this frame's framebuffer size, `exposed` whether the window's content was lost,
// `partial` whether the window presents only the rectangles that changed
// (GLX_MESA_copy_sub_buffer; else every frame is drawn whole and swapped).
PresentPlan plan_present(const LastPresent& last, FramebufferSize now, bool exposed, bool partial);

}  // namespace fieldlens::gui
