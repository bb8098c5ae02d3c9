// X errors reported and survived (app/gui/x_error_handler.h): requests that fail on a real Xvfb,
// a core one and an extension's, leave the process running and come out as one line each that
// names the request. Skips when Xvfb is missing.
#include <gtest/gtest.h>

#include <string>

#include "child_process.h"

#include "app/gui/x_error_handler.h"

#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>

namespace fieldlens::gui {
namespace {

TEST(XErrorHandler, DescribesAnErrorLikeXlibWithoutExiting) {
  EXPECT_EQ(describe_x_error("BadValue (integer parameter out of range for operation)", "MIT-SHM X_ShmPutImage", 130, 3,
                             0xfff06000),
            "X error BadValue (integer parameter out of range for operation) in MIT-SHM X_ShmPutImage (request "
            "130.3), value 0xfff06000; carrying on");
  EXPECT_EQ(describe_x_error("BadWindow (invalid Window parameter)", "X_MapWindow", 8, 0, 0x42),
            "X error BadWindow (invalid Window parameter) in X_MapWindow (request 8), value 0x42; carrying on");
  EXPECT_EQ(describe_x_error("", "", 200, 7, 0), "X error (unknown) in (request 200.7), value 0x0; carrying on");
}

class XErrorHandlerOnXvfb : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto xvfb_path = test::find_in_path("Xvfb");
    if (!xvfb_path) GTEST_SKIP() << "no Xvfb in PATH: X errors are not tested on a server";
    ASSERT_TRUE(xvfb_.start({*xvfb_path, "-displayfd", "3", "-screen", "0", "640x480x24", "-nolisten", "tcp"}, 3, {}));
    const auto number = xvfb_.line(test::Clock::now() + std::chrono::seconds(10));
    ASSERT_TRUE(number) << "Xvfb did not say its display";
    display_ = XOpenDisplay((":" + *number).c_str());
    ASSERT_NE(display_, nullptr);
  }
  void TearDown() override {
    XSetErrorHandler(nullptr);
    if (display_) XCloseDisplay(display_);
    xvfb_.stop();
  }
  // What report_x_errors() prints.
  static std::string reported() {
    testing::internal::CaptureStderr();
    report_x_errors();
    return testing::internal::GetCapturedStderr();
  }

  test::Child xvfb_;
  Display* display_ = nullptr;
};

TEST_F(XErrorHandlerOnXvfb, ACoreRequestsErrorIsReportedAndSurvived) {
  if (IsSkipped() || HasFatalFailure()) return;
  catch_x_errors();
  XMapWindow(display_, 0x7fffffff);  // no such window: Xlib's own handler would exit here
  XSync(display_, False);
  EXPECT_EQ(reported(),
            "fieldlens: X error BadWindow (invalid Window parameter) in X_MapWindow (request 8), value 0x7fffffff; "
            "carrying on\n");
  EXPECT_EQ(reported(), "") << "each error is reported once";
  // The connection still works.
  XWindowAttributes a{};
  EXPECT_TRUE(XGetWindowAttributes(display_, DefaultRootWindow(display_), &a));
  EXPECT_EQ(a.width, 640);
}

TEST_F(XErrorHandlerOnXvfb, AnExtensionsRequestIsNamedWithItsExtension) {
  if (IsSkipped() || HasFatalFailure()) return;
  int event_base = 0, error_base = 0, major = 0, minor = 0;
  if (!XTestQueryExtension(display_, &event_base, &error_base, &major, &minor)) GTEST_SKIP() << "no XTest";
  int opcode = 0;
  ASSERT_TRUE(XQueryExtension(display_, "XTEST", &opcode, &event_base, &error_base));
  catch_x_errors();
  XTestFakeKeyEvent(display_, 0, True, CurrentTime);  // keycode 0 is below every keyboard's range
  XSync(display_, False);
  EXPECT_EQ(reported(), "fieldlens: X error BadValue (integer parameter out of range for operation) in XTEST "
                        "X_XTestFakeInput (request " + std::to_string(opcode) + ".2), value 0x0; carrying on\n");
}

TEST_F(XErrorHandlerOnXvfb, ManyErrorsAreCountedBeyondTheFewKept) {
  if (IsSkipped() || HasFatalFailure()) return;
  catch_x_errors();
  for (int i = 0; i < 20; ++i) XMapWindow(display_, 0x7fffff00u + static_cast<unsigned>(i));
  XSync(display_, False);
  const std::string out = reported();
  std::size_t lines = 0;
  for (const char c : out) lines += c == '\n';
  EXPECT_EQ(lines, 9u) << out;  // 8 named, then a count
  EXPECT_NE(out.find("fieldlens: 12 more X errors\n"), std::string::npos) << out;
}

}  // namespace
}  // namespace fieldlens::gui
