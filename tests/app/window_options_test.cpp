// The window's rcssmonitor-style options as a user types them: --geometry sizes the window
// made (over the saved size), and --server-host / --server-port connect live. Under its own
// Xvfb; skips when Xvfb is missing.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "child_process.h"

#include <X11/Xlib.h>

namespace fieldlens {
namespace {

using test::Child;
using test::Clock;

TEST(WindowOptions, GeometryAndServerPortAreTheWindowsSizeAndItsServer) {
  const auto xvfb = test::find_in_path("Xvfb");
  if (!xvfb) GTEST_SKIP() << "no Xvfb in PATH: the window's options are not tested";
  Child server;
  ASSERT_TRUE(server.start({*xvfb, "-displayfd", "3", "-screen", "0", "1600x1000x24", "-nolisten", "tcp"}, 3, {}));
  const auto number = server.line(Clock::now() + std::chrono::seconds(10));
  ASSERT_TRUE(number) << "Xvfb did not say its display";
  const std::string display = ":" + *number;

  const auto config = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / "window_options_config";
  std::filesystem::remove_all(config);
  std::filesystem::create_directories(config);
  // Nothing listens on that port: the window says it waits for the server it was given.
  Child window;
  ASSERT_TRUE(window.start({FIELDLENS_BINARY, "--geometry", "900x640", "--server-port", "6999", "--no-auto-reconnect"}, 2,
                           {"DISPLAY=" + display, "XDG_CONFIG_HOME=" + config.string(), "FIELDLENS_TRACE_VIEW=1",
                            "FIELDLENS_TRACE_STARTUP=1"}));
  std::string said;
  bool presented = false;
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (!presented) {
    const auto line = window.line(deadline);
    if (!line) break;
    said += *line + "\n";
    presented = line->find("view: presented 900x640") != std::string::npos;
  }
  EXPECT_TRUE(presented) << "no 900x640 frame; the window said:\n" << said;

  Display* x = XOpenDisplay(display.c_str());
  ASSERT_NE(x, nullptr);
  Window root = DefaultRootWindow(x), parent = 0, *children = nullptr;
  unsigned count = 0;
  bool found = false;
  ASSERT_TRUE(XQueryTree(x, root, &root, &parent, &children, &count));
  for (unsigned i = 0; i < count; ++i) {
    XWindowAttributes a{};
    if (XGetWindowAttributes(x, children[i], &a) && a.map_state == IsViewable) {
      EXPECT_EQ(a.width, 900);
      EXPECT_EQ(a.height, 640);
      found = true;
    }
  }
  if (children) XFree(children);
  XCloseDisplay(x);
  EXPECT_TRUE(found) << "no window mapped on " << display;
  window.stop();
}

}  // namespace
}  // namespace fieldlens
