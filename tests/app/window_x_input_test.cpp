// The real window under its own Xvfb, driven by X input (XTest): the pointer moves onto a
// player and clicks it, then Space is pressed; the window's FIELDLENS_TRACE_VIEW lines on
// stderr say what it selected and whether it plays. And File > Open's path box takes typed
// UTF-8 text, a dead key's Compose sequence included (X's input method, which glfwInit opens).
// Skips when Xvfb or XTest is missing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "child_process.h"

#include "app/headless/image.h"
#include "app/view/field_transform.h"
#include "app/view/game_loading.h"
#include "app/view/timeline_source.h"

// After Eigen (through the views): X.h defines Success, which Eigen's headers refuse.
#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

namespace fieldlens {
namespace {

using Clock = test::Clock;
using test::Child;
using test::find_in_path;

// The sample's first show: the player farthest from every other player and the ball (so the
// click cannot pick another), as a point on the window's field viewport.
struct Target {
  model::PlayerRef player;
  model::Vec2 screen;
};
std::optional<Target> lonely_player(const view::Viewport& viewport) {
  const monitor::LoadResult sample = view::load_sample();
  const view::TimelineSource source(sample.timeline);
  if (source.size() == 0) return std::nullopt;
  const model::WorldState world = source.world(0);
  const view::FieldTransform t(viewport, source.geometry(), view::FieldCamera{});
  std::optional<Target> best;
  double best_gap = 0;
  for (const model::Player& p : world.players) {
    if (p.unum == 0 || !p.on_pitch()) continue;
    double gap = (p.position - world.ball.position).norm();
    for (const model::Player& q : world.players)
      if (q.unum != 0 && !(q.ref() == p.ref())) gap = std::min(gap, (p.position - q.position).norm());
    const model::Vec2 s = t.to_screen(p.position);
    // Inside the field viewport, clear of its edges (panels overlap them).
    const bool inside = s.x() > viewport.origin.x() + 80 && s.x() < viewport.origin.x() + viewport.size.x() - 340 &&
                        s.y() > viewport.origin.y() + 40 && s.y() < viewport.origin.y() + viewport.size.y() - 40;
    if (inside && gap > best_gap) {
      best_gap = gap;
      best = Target{p.ref(), s};
    }
  }
  return best;
}

std::string name_of(const model::PlayerRef& p) {
  char name[8];
  std::snprintf(name, sizeof name, "%c%d", p.side == model::Side::Left ? 'l' : 'r', p.unum);
  return name;
}

// What the window last said (FIELDLENS_TRACE_VIEW lines), read as they come.
struct WindowSays {
  std::optional<view::Viewport> field;
  std::string selected;  // "l9", "none"
  std::optional<bool> playing;
  bool text_input = false;  // a text box has the keyboard
  std::string all;

  void take(const std::string& line) {
    all += line + "\n";
    double x = 0, y = 0, w = 0, h = 0;
    char name[16] = {};
    if (std::sscanf(line.c_str(), "view: field viewport %lf %lf %lf %lf", &x, &y, &w, &h) == 4) {
      field = view::Viewport{{x, y}, {w, h}};
    } else if (std::sscanf(line.c_str(), "view: selected %15s", name) == 1) {
      selected = name;
    } else if (line == "view: playing" || line == "view: paused") {
      playing = line == "view: playing";
    } else if (line == "view: text input on" || line == "view: text input off") {
      text_input = line == "view: text input on";
    }
  }
  // Reads the window's lines until `done()` or `seconds` pass; whether done() became true.
  template <class Done>
  bool until(Child& window, double seconds, Done done) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    while (!done()) {
      const auto l = window.line(deadline);
      if (!l) return done();
      take(*l);
    }
    return true;
  }
};

// Each test's own Xvfb (with XTest) and an empty config folder; closed and removed after it.
class WindowXInput : public ::testing::Test {
 protected:
  // Skips when Xvfb or XTest is missing.
  void start_display(const std::string& config_name) {
    const auto xvfb_path = find_in_path("Xvfb");
    if (!xvfb_path) GTEST_SKIP() << "no Xvfb in PATH: the window's X input is not tested";
    config = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / config_name;
    std::filesystem::remove_all(config);
    std::filesystem::create_directories(config);
    ASSERT_TRUE(xvfb.start({*xvfb_path, "-displayfd", "3", "-screen", "0", "1280x800x24", "-nolisten", "tcp"}, 3, {}));
    const auto display_number = xvfb.line(Clock::now() + std::chrono::seconds(10));
    ASSERT_TRUE(display_number) << "Xvfb did not say its display";
    display_name = ":" + *display_number;
    display = XOpenDisplay(display_name.c_str());
    ASSERT_NE(display, nullptr) << "cannot open " << display_name;
    int event_base = 0, error_base = 0, major = 0, minor = 0;
    if (!XTestQueryExtension(display, &event_base, &error_base, &major, &minor))
      GTEST_SKIP() << "Xvfb has no XTest extension";
  }
  void TearDown() override {
    if (display) XCloseDisplay(display);
    xvfb.stop();
    if (!config.empty()) std::filesystem::remove_all(config);
  }

  std::filesystem::path config;
  Child xvfb;
  std::string display_name;
  Display* display = nullptr;
};

TEST_F(WindowXInput, AClickSelectsAPlayerAndSpacePlays) {
  start_display("window_x_input_config");
  if (IsSkipped() || HasFatalFailure()) return;

  Child window;
  ASSERT_TRUE(window.start({FIELDLENS_BINARY}, 2,
                           {"DISPLAY=" + display_name, "XDG_CONFIG_HOME=" + config.string(), "FIELDLENS_TRACE_VIEW=1"}));
  WindowSays says;
  ASSERT_TRUE(says.until(window, 20, [&] { return says.field && says.playing; }))
      << "the window did not draw a frame; it said:\n" << says.all;
  // It opens with the ball holder selected (auto-select of the player nearest the ball).
  EXPECT_NE(says.selected, "none") << "the window said:\n" << says.all;
  EXPECT_FALSE(*says.playing);

  // The window's place on the root window (no window manager here: normally 0, 0).
  Window root = DefaultRootWindow(display), parent = 0, *children = nullptr;
  unsigned count = 0;
  int window_x = 0, window_y = 0;
  if (XQueryTree(display, root, &root, &parent, &children, &count)) {
    for (unsigned i = 0; i < count; ++i) {
      XWindowAttributes a{};
      Window child = 0;
      if (XGetWindowAttributes(display, children[i], &a) && a.map_state == IsViewable)
        XTranslateCoordinates(display, children[i], root, 0, 0, &window_x, &window_y, &child);
    }
    XFree(children);
  }

  // A loaded machine may be slow to map, lay out and settle the window: the click is tried
  // again (at the field's latest place) until the window says it selected that player.
  std::optional<Target> target;
  for (int attempt = 0; attempt < 5 && !(target && says.selected == name_of(target->player)); ++attempt) {
    says.until(window, 0.05, [] { return false; });  // take any newer layout first
    target = lonely_player(*says.field);
    ASSERT_TRUE(target) << "no player of the sample's first show inside the field";
    const int px = window_x + static_cast<int>(std::lround(target->screen.x()));
    const int py = window_y + static_cast<int>(std::lround(target->screen.y()));
    XTestFakeMotionEvent(display, -1, px, py, CurrentTime);
    XFlush(display);
    // A frame with the cursor there before the click: a press in the same frame as the move
    // would count as a drag of the player (what-if), not as a click that selects it.
    says.until(window, 0.3, [] { return false; });
    XTestFakeButtonEvent(display, 1, True, CurrentTime);
    XTestFakeButtonEvent(display, 1, False, CurrentTime);
    XFlush(display);
    says.until(window, 1.5, [&] { return says.selected == name_of(target->player); });
  }
  ASSERT_TRUE(target);
  EXPECT_EQ(says.selected, name_of(target->player)) << "the window said:\n" << says.all;

  // Held for a while as a finger does: ImGui 1.86 keeps keys as up/down state, so a press
  // and release handled before one frame would not be seen at all (mouse buttons would).
  const KeyCode space = XKeysymToKeycode(display, XK_space);
  for (int attempt = 0; attempt < 3 && !*says.playing; ++attempt) {
    XTestFakeKeyEvent(display, space, True, CurrentTime);
    XFlush(display);
    says.until(window, 0.1, [] { return false; });
    XTestFakeKeyEvent(display, space, False, CurrentTime);
    XFlush(display);
    says.until(window, 2, [&] { return *says.playing; });
  }
  EXPECT_TRUE(*says.playing) << "Space did not start playing; the window said:\n" << says.all;

  window.stop();
}

// A keycode with no key symbol in `display`'s map, above `after`: somewhere to put a key
// the default (us) layout does not have.
std::optional<KeyCode> unused_keycode(Display* display, int after) {
  int min_code = 0, max_code = 0;
  XDisplayKeycodes(display, &min_code, &max_code);
  int per_code = 0;
  KeySym* map = XGetKeyboardMapping(display, static_cast<KeyCode>(min_code), max_code - min_code + 1, &per_code);
  if (!map) return std::nullopt;
  std::optional<KeyCode> found;
  for (int code = std::max(min_code, after + 1); code <= max_code && !found; ++code) {
    bool empty = true;
    for (int i = 0; i < per_code; ++i) empty = empty && map[(code - min_code) * per_code + i] == NoSymbol;
    if (empty) found = static_cast<KeyCode>(code);
  }
  XFree(map);
  return found;
}

// A typed character: press and release (ImGui queues characters, so no frame needs to see
// the key down, unlike Enter and shortcuts, which ImGui 1.86 reads as up/down state).
void type_key(Display* display, KeyCode code) {
  XTestFakeKeyEvent(display, code, True, CurrentTime);
  XTestFakeKeyEvent(display, code, False, CurrentTime);
  XFlush(display);
}

TEST_F(WindowXInput, TheOpenBoxTakesTypedUtf8TextAndADeadKey) {
  start_display("window_x_text_config");
  if (IsSkipped() || HasFatalFailure()) return;
  // Two keys the us layout lacks, mapped before the window reads the map: u with diaeresis
  // (plain UTF-8) and a dead acute (text only through the input method's Compose table).
  const std::optional<KeyCode> u_umlaut = unused_keycode(display, 8);
  ASSERT_TRUE(u_umlaut) << "no free keycode in Xvfb's map";
  const std::optional<KeyCode> dead_acute = unused_keycode(display, *u_umlaut);
  ASSERT_TRUE(dead_acute) << "no second free keycode in Xvfb's map";
  KeySym u_sym = XK_udiaeresis, dead_sym = XK_dead_acute;
  XChangeKeyboardMapping(display, *u_umlaut, 1, &u_sym, 1);
  XChangeKeyboardMapping(display, *dead_acute, 1, &dead_sym, 1);
  XSync(display, False);

  Child window;
  ASSERT_TRUE(window.start({FIELDLENS_BINARY}, 2,
                           {"DISPLAY=" + display_name, "XDG_CONFIG_HOME=" + config.string(), "FIELDLENS_TRACE_VIEW=1",
                            "LANG=C.UTF-8", "LC_ALL=C.UTF-8"}));
  WindowSays says;
  ASSERT_TRUE(says.until(window, 20, [&] { return says.field && says.playing; }))
      << "the window did not draw a frame; it said:\n" << says.all;
  // Keyboard focus follows the pointer here (no window manager): put it on the window.
  XTestFakeMotionEvent(display, -1, 640, 400, CurrentTime);
  XFlush(display);
  says.until(window, 0.2, [] { return false; });

  const auto key = [&](KeySym sym) { return XKeysymToKeycode(display, sym); };
  // Ctrl+O opens the box, which takes the keyboard as it appears: held until the window says
  // so (a loaded machine may be slow to draw the frames that see the keys down).
  XTestFakeKeyEvent(display, key(XK_Control_L), True, CurrentTime);
  XTestFakeKeyEvent(display, key(XK_o), True, CurrentTime);
  XFlush(display);
  says.until(window, 10, [&] { return says.text_input; });
  XTestFakeKeyEvent(display, key(XK_o), False, CurrentTime);
  XTestFakeKeyEvent(display, key(XK_Control_L), False, CurrentTime);
  XFlush(display);
  ASSERT_TRUE(says.text_input) << "Ctrl+O gave no text box the keyboard; the window said:\n" << says.all;
  // "/nonexist-ü-é.rcg": é from the dead acute and e.
  const std::vector<KeyCode> typed = {key(XK_slash), key(XK_n), key(XK_o), key(XK_n), key(XK_e),    key(XK_x),
                                      key(XK_i),     key(XK_s), key(XK_t), key(XK_minus), *u_umlaut, key(XK_minus),
                                      *dead_acute,   key(XK_e), key(XK_period), key(XK_r), key(XK_c), key(XK_g)};
  for (const KeyCode code : typed) type_key(display, code);
  // Enter, held until the box lets go of the keyboard: the window then tries to open what
  // was typed and says it cannot, naming the path.
  XTestFakeKeyEvent(display, key(XK_Return), True, CurrentTime);
  XFlush(display);
  says.until(window, 10, [&] { return !says.text_input; });
  XTestFakeKeyEvent(display, key(XK_Return), False, CurrentTime);
  XFlush(display);
  const std::string path = "/nonexist-\xC3\xBC-\xC3\xA9.rcg";
  says.until(window, 5, [&] { return says.all.find("cannot open") != std::string::npos; });
  EXPECT_NE(says.all.find("cannot open " + path), std::string::npos) << "the window said:\n" << says.all;

  window.stop();
}

// Ctrl+S saves the window's frame, and it is the frame `fieldlens render --ui` draws of the
// same state (the sample's first show, L1 selected, the default overlays), within the
// goldens' tolerance (the window's GLX and render's EGL are both llvmpipe here).
TEST_F(WindowXInput, CtrlSSavesWhatRenderDrawsOfTheSameState) {
  start_display("window_x_ctrl_s_config");
  if (IsSkipped() || HasFatalFailure()) return;
  const std::filesystem::path shot = std::filesystem::current_path() / "fieldlens-screenshot.png";
  std::filesystem::remove(shot);
  Child window;
  ASSERT_TRUE(window.start({FIELDLENS_BINARY}, 2,
                           {"DISPLAY=" + display_name, "XDG_CONFIG_HOME=" + config.string(), "FIELDLENS_TRACE_VIEW=1"}));
  WindowSays says;
  ASSERT_TRUE(says.until(window, 20, [&] { return says.field && says.playing; }))
      << "the window did not draw a frame; it said:\n" << says.all;
  XTestFakeMotionEvent(display, -1, 5, 790, CurrentTime);  // keyboard focus; off the pitch (no tooltip)
  XFlush(display);
  says.until(window, 0.2, [] { return false; });
  const auto key = [&](KeySym sym) { return XKeysymToKeycode(display, sym); };
  const auto hold = [&](std::vector<KeySym> syms, auto done) {
    for (const KeySym s : syms) XTestFakeKeyEvent(display, key(s), True, CurrentTime);
    XFlush(display);
    says.until(window, 10, done);
    for (auto it = syms.rbegin(); it != syms.rend(); ++it) XTestFakeKeyEvent(display, key(*it), False, CurrentTime);
    XFlush(display);
  };
  hold({XK_1}, [&] { return says.selected == "l1"; });
  ASSERT_EQ(says.selected, "l1") << "the window said:\n" << says.all;
  hold({XK_Control_L, XK_s}, [&] { return says.all.find("fieldlens: saved") != std::string::npos; });
  ASSERT_NE(says.all.find("fieldlens: saved"), std::string::npos) << "Ctrl+S saved nothing; the window said:\n" << says.all;
  window.stop();

  const std::filesystem::path rendered = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / "ctrl_s_render.png";
  const std::string command = std::string(FIELDLENS_BINARY) +
                              " render --sample --cycle 1000 --ui --size 1280x800 --overlays heatmap,arcs,decisions"
                              " --select l1 --out " + rendered.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  headless::Image saved, expected;
  std::string error;
  ASSERT_TRUE(headless::read_png(shot.string(), saved, error)) << error;
  ASSERT_TRUE(headless::read_png(rendered.string(), expected, error)) << error;
  ASSERT_EQ(saved.width, expected.width);
  ASSERT_EQ(saved.height, expected.height);
  const headless::ImageDiff diff = headless::compare_images(expected, saved, 8);
  EXPECT_LE(diff.differing, static_cast<long>(0.003 * saved.width * saved.height))
      << "the saved frame differs from render's: " << shot << " vs " << rendered;
  if (!HasFailure()) std::filesystem::remove(shot);
}

}  // namespace
}  // namespace fieldlens
