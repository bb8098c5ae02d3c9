// The real window, with its partial redraw (GLX_MESA_copy_sub_buffer), resized, shown full
// screen (F11), exposed and unmapped under its own Xvfb, against a reference: the same binary
// with FIELDLENS_FULL_REDRAW=1 (every frame drawn whole and swapped) in a second Xvfb of the same
// size, given the same steps. After each step both say "view: presented WxH"
// (FIELDLENS_TRACE_VIEW), and the pictures read back from the two X servers (XGetImage on the
// window) must be the same, pixel for pixel: both windows show the sample's first show, paused,
// with the pointer at the same place, so nothing legitimately differs once they settle (no text
// box has the keyboard, so no cursor blinks). A window that differs is read again until the
// step's deadline (the decision strip fills in, hover tooltips come): a wrong picture stays
// wrong, a late one catches up. On a difference the three PNGs (reference, window, differing
// pixels in red) go to the test's output folder. Skips when Xvfb or XTest is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "child_process.h"

#include "app/headless/image.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

namespace fieldlens {
namespace {

using test::Child;
using test::Clock;

// The test's own X errors (a window read back while it changes) are counted, not fatal.
int g_test_x_errors = 0;
int count_x_error(Display*, XErrorEvent*) {
  ++g_test_x_errors;
  return 0;
}

struct Size {
  int width = 0, height = 0;
};

std::string text(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// One Xvfb, 1920x1200 (F11 makes the window that size), and our connection to it.
struct XServer {
  Child process;
  std::string name;
  Display* display = nullptr;
  ~XServer() {
    if (display) XCloseDisplay(display);
  }
};

// A fieldlens window on one of the servers and what it said on stderr.
struct Viewer {
  std::string label;
  XServer* server = nullptr;
  Child process;
  Window window = 0;
  std::string said;
  std::size_t presented_from = 0;  // where in `said` to look for the next "view: presented"

  // Reads its lines until it says "view: presented WxH" (after the last call) or `seconds`
  // pass; false when it did not (or it ended).
  bool wait_presented(Size size, double seconds) {
    const std::string wanted = "view: presented " + text(size) + "\n";
    const auto deadline = after(seconds);
    while (true) {
      if (const std::size_t at = said.find(wanted, presented_from); at != std::string::npos) {
        presented_from = at + wanted.size();
        return true;
      }
      const auto line = process.line(deadline);
      if (!line) return false;
      said += *line + "\n";
    }
  }
  // Takes what it said meanwhile, for at most `seconds`.
  void listen(double seconds) {
    const auto deadline = after(seconds);
    while (const auto line = process.line(deadline)) said += *line + "\n";
  }
};

// The top-level window named "fieldlens" (WM_NAME), or 0.
Window find_fieldlens_window(Display* display) {
  Window root = DefaultRootWindow(display), parent = 0, *children = nullptr, found = 0;
  unsigned count = 0;
  if (!XQueryTree(display, root, &root, &parent, &children, &count)) return 0;
  for (unsigned i = 0; i < count && !found; ++i) {
    XTextProperty name{};
    if (XGetWMName(display, children[i], &name) && name.value) {
      if (std::string(reinterpret_cast<const char*>(name.value), name.nitems) == "fieldlens") found = children[i];
      XFree(name.value);
    }
  }
  if (children) XFree(children);
  return found;
}

// The window's pixels as the X server shows them, RGBA, top row first.
headless::Image read_window(Display* display, Window window, Size size) {
  headless::Image image;
  XImage* x = XGetImage(display, window, 0, 0, static_cast<unsigned>(size.width), static_cast<unsigned>(size.height),
                        AllPlanes, ZPixmap);
  if (!x) return image;
  const auto shift_of = [](unsigned long mask) {
    int shift = 0;
    while (mask && !(mask & 1)) {
      mask >>= 1;
      ++shift;
    }
    return shift;
  };
  const int r = shift_of(x->red_mask), g = shift_of(x->green_mask), b = shift_of(x->blue_mask);
  image.width = size.width;
  image.height = size.height;
  image.rgba.resize(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) * 4);
  std::size_t at = 0;
  for (int y = 0; y < size.height; ++y)
    for (int px = 0; px < size.width; ++px) {
      const unsigned long pixel = XGetPixel(x, px, y);
      image.rgba[at++] = static_cast<std::uint8_t>((pixel & x->red_mask) >> r);
      image.rgba[at++] = static_cast<std::uint8_t>((pixel & x->green_mask) >> g);
      image.rgba[at++] = static_cast<std::uint8_t>((pixel & x->blue_mask) >> b);
      image.rgba[at++] = 255;
    }
  XDestroyImage(x);
  return image;
}

// How many different colours `image` has, counting up to `enough`.
std::size_t colours_in(const headless::Image& image, std::size_t enough) {
  std::vector<std::uint32_t> seen;
  for (std::size_t i = 0; i + 3 < image.rgba.size() && seen.size() < enough; i += 4) {
    const std::uint32_t c = image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16;
    if (std::find(seen.begin(), seen.end(), c) == seen.end()) seen.push_back(c);
  }
  return seen.size();
}

Size window_size(Display* display, Window window) {
  XWindowAttributes a{};
  if (!XGetWindowAttributes(display, window, &a)) return {};
  return {a.width, a.height};
}

class WindowResize : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto xvfb = test::find_in_path("Xvfb");
    if (!xvfb) GTEST_SKIP() << "no Xvfb in PATH: the window's resizing is not tested";
    XSetErrorHandler(count_x_error);
    out_ = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / "window_resize";
    std::filesystem::remove_all(out_);
    std::filesystem::create_directories(out_);
    for (XServer* server : {&reference_server_, &tested_server_}) {
      ASSERT_TRUE(server->process.start({*xvfb, "-displayfd", "3", "-screen", "0", "1920x1200x24", "-nolisten", "tcp"}, 3, {}));
      const auto number = server->process.line(after(10));
      ASSERT_TRUE(number) << "Xvfb did not say its display";
      server->name = ":" + *number;
      server->display = XOpenDisplay(server->name.c_str());
      ASSERT_NE(server->display, nullptr) << "cannot open " << server->name;
      int event_base = 0, error_base = 0, major = 0, minor = 0;
      if (!XTestQueryExtension(server->display, &event_base, &error_base, &major, &minor))
        GTEST_SKIP() << "Xvfb has no XTest extension";
      // The same place in both (over the window at every size the steps compare but 1x1).
      XTestFakeMotionEvent(server->display, -1, 300, 200, CurrentTime);
      XSync(server->display, False);
    }
    reference_.label = "reference (FIELDLENS_FULL_REDRAW=1)";
    reference_.server = &reference_server_;
    tested_.label = "window";
    tested_.server = &tested_server_;
    for (Viewer* v : viewers()) {
      const std::filesystem::path config = out_ / (v == &reference_ ? "reference_config" : "window_config");
      std::filesystem::create_directories(config);
      std::vector<std::string> env = {"DISPLAY=" + v->server->name, "XDG_CONFIG_HOME=" + config.string(),
                                      "FIELDLENS_TRACE_VIEW=1"};
      if (v == &reference_) env.push_back("FIELDLENS_FULL_REDRAW=1");
      else env.push_back("FIELDLENS_FULL_REDRAW=0");
      ASSERT_TRUE(v->process.start({FIELDLENS_BINARY}, 2, env));
    }
    for (Viewer* v : viewers()) {
      ASSERT_TRUE(v->wait_presented({1280, 800}, 30)) << v->label << " drew no first frame; it said:\n" << v->said;
      v->window = find_fieldlens_window(v->server->display);
      ASSERT_NE(v->window, 0u) << "no window named fieldlens on " << v->server->name;
    }
  }

  void TearDown() override {
    for (Viewer* v : viewers()) v->process.stop();
    XSetErrorHandler(nullptr);
  }

  std::vector<Viewer*> viewers() { return {&reference_, &tested_}; }

  // Both windows present a whole frame of `size` (after a step) within 10 s.
  void wait_presented(const std::string& step, Size size) {
    for (Viewer* v : viewers())
      ASSERT_TRUE(v->wait_presented(size, 10)) << v->label << " presented no " << text(size) << " frame after " << step
                                               << (v->process.running() ? "" : " (it ended)") << "; it said:\n"
                                               << v->said;
  }

  // After `step`, both windows presented `size`, the tested one still runs, and both show the
  // same picture before `seconds` pass.
  void expect_same_picture(const std::string& step, Size size, double seconds = 6) {
    SCOPED_TRACE(step);
    wait_presented(step, size);
    if (HasFatalFailure()) return;
    compare(step, size, seconds);
  }

  void compare(const std::string& step, Size size, double seconds) {
    const auto deadline = after(seconds);
    headless::ImageDiff diff;
    headless::Image expected, actual;
    while (true) {
      for (Viewer* v : viewers()) {
        const Size now = window_size(v->server->display, v->window);
        ASSERT_EQ(text(now), text(size)) << v->label << "'s window after " << step;
      }
      expected = read_window(reference_server_.display, reference_.window, size);
      actual = read_window(tested_server_.display, tested_.window, size);
      ASSERT_FALSE(expected.empty() || actual.empty()) << "XGetImage failed";
      // Not two blank windows: the field's grass, lines, players and panels.
      if (size.width >= 100) {
        ASSERT_GE(colours_in(expected, 8), 8u) << "the reference drew nothing";
      }
      diff = headless::compare_images(expected, actual, /*tolerance=*/0);
      if (diff.differing == 0 || Clock::now() > deadline) break;
      for (Viewer* v : viewers()) v->listen(0.1);
    }
    ASSERT_TRUE(tested_.process.running()) << "the window ended after " << step << "; it said:\n" << tested_.said;
    if (diff.differing == 0) return;
    std::string error;
    const std::string name = step.substr(0, step.find(' '));
    headless::write_png((out_ / (name + "_reference.png")).string(), expected, error);
    headless::write_png((out_ / (name + "_window.png")).string(), actual, error);
    headless::write_png((out_ / (name + "_diff.png")).string(), diff.visual, error);
    ADD_FAILURE() << "after " << step << ", " << diff.differing << " of " << size.width * size.height
                  << " pixels differ from the full redraw's (largest channel difference " << diff.max_channel_diff
                  << "); see " << (out_ / (name + "_*.png")).string() << "; the window said:\n"
                  << tested_.said;
  }

  void resize_both(int x, int y, Size size, bool move) {
    for (Viewer* v : viewers()) {
      if (move) XMoveResizeWindow(v->server->display, v->window, x, y, size.width, size.height);
      else XResizeWindow(v->server->display, v->window, static_cast<unsigned>(size.width), static_cast<unsigned>(size.height));
      XFlush(v->server->display);
    }
  }

  // F11 until the window has the size it toggles to: held for a moment as a finger does (ImGui
  // 1.86 keeps keys as up/down state, so a press and release handled before one frame would not
  // be seen; held past its repeat delay, 275 ms, the key would toggle again), and pressed again
  // when a loaded machine drew no frame meanwhile.
  void press_f11(Size toggles_to) {
    for (Viewer* v : viewers()) {
      Display* d = v->server->display;
      const KeyCode f11 = XKeysymToKeycode(d, XK_F11);
      for (int attempt = 0; attempt < 3; ++attempt) {
        XTestFakeMotionEvent(d, -1, 300, 200, CurrentTime);  // the keyboard follows the pointer (no window manager)
        XTestFakeKeyEvent(d, f11, True, CurrentTime);
        XFlush(d);
        v->listen(0.1);
        XTestFakeKeyEvent(d, f11, False, CurrentTime);
        XFlush(d);
        const auto deadline = after(3);
        while (text(window_size(d, v->window)) != text(toggles_to) && Clock::now() < deadline) v->listen(0.05);
        if (text(window_size(d, v->window)) == text(toggles_to)) break;
      }
    }
  }

  // Another window over part of the fieldlens one, then gone: X asks it to draw that part again.
  void cover_and_uncover() {
    for (Viewer* v : viewers()) {
      Display* d = v->server->display;
      XSetWindowAttributes a{};
      a.override_redirect = True;
      a.background_pixel = WhitePixel(d, DefaultScreen(d));
      const Window cover = XCreateWindow(d, DefaultRootWindow(d), 500, 300, 400, 250, 0, CopyFromParent, InputOutput,
                                         CopyFromParent, CWOverrideRedirect | CWBackPixel, &a);
      XMapRaised(d, cover);
      XSync(d, False);
      XDestroyWindow(d, cover);
      XSync(d, False);
    }
  }

  // Unmapped (as a minimised window is) and mapped again.
  void unmap_and_map() {
    for (Viewer* v : viewers()) {
      XUnmapWindow(v->server->display, v->window);
      XSync(v->server->display, False);
    }
    for (Viewer* v : viewers()) v->listen(0.2);
    for (Viewer* v : viewers()) {
      XMapWindow(v->server->display, v->window);
      XSync(v->server->display, False);
    }
  }

  std::filesystem::path out_;
  XServer reference_server_, tested_server_;
  Viewer reference_, tested_;
};

TEST_F(WindowResize, EachSizeFullScreenAndExposeShowsTheFullRedrawsPicture) {
  if (IsSkipped() || HasFatalFailure()) return;
  compare("start at 1280x800", {1280, 800}, 6);
  struct Step {
    std::string name;
    std::function<void()> act;
    Size size;
  };
  const std::vector<Step> steps = {
      {"shrink to 900x560", [&] { resize_both(0, 0, {900, 560}, false); }, {900, 560}},
      {"grow to 1600x1000", [&] { resize_both(0, 0, {1600, 1000}, false); }, {1600, 1000}},
      {"tiny 1x1", [&] { resize_both(0, 0, {1, 1}, false); }, {1, 1}},
      {"move_and_resize to 1100x700 at 40,30", [&] { resize_both(40, 30, {1100, 700}, true); }, {1100, 700}},
      {"F11 to full screen", [&] { press_f11({1920, 1200}); }, {1920, 1200}},
      {"F11_back to 1100x700", [&] { press_f11({1100, 700}); }, {1100, 700}},
      {"expose of a part", [&] { cover_and_uncover(); }, {1100, 700}},
      {"unmap_and_map", [&] { unmap_and_map(); }, {1100, 700}},
  };
  for (const Step& step : steps) {
    if (HasFatalFailure()) return;
    step.act();
    expect_same_picture(step.name, step.size);
  }
  if (HasFatalFailure()) return;

  tested_.listen(0.05);
  EXPECT_EQ(tested_.said.find("X error"), std::string::npos) << "the window said:\n" << tested_.said;
  EXPECT_EQ(tested_.said.find("X Error"), std::string::npos) << "the window said:\n" << tested_.said;
  EXPECT_EQ(g_test_x_errors, 0) << "the test's own X requests failed";
}

}  // namespace
}  // namespace fieldlens
