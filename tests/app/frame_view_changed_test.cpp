// The frame's view_changed(): the view a frame draws from is compared whole (view::DrawnView),
// so a change the old field-by-field comparison left out (the open dialog, auto-select) makes
// the window draw the next frame too; an idle frame changes nothing.
#include <gtest/gtest.h>

#include "imgui.h"

#include "app/headless/headless_renderer.h"
#include "app/view/keys.h"
#include "app/view/picking.h"
#include "scene.h"

namespace fieldlens {
namespace {

class FrameViewChanged : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = std::make_unique<view::WorldListSource>(std::vector<model::WorldState>{testing::attack_scene()},
                                                      model::FieldGeometry{}, testing::three_types());
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(640, 400, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    for (int i = 0; i < 3; ++i) renderer_->frame(view_, *source_, status_);
  }
  // One frame with `key` down (and Ctrl when asked), then whether that frame changed the view.
  bool press(int key, bool ctrl = false) {
    ImGuiIO& io = renderer_->io();
    io.KeyCtrl = ctrl;
    io.KeysDown[key] = true;
    renderer_->frame(view_, *source_, status_);
    const bool changed = renderer_->renderer().view_changed();
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    return changed;
  }

  std::unique_ptr<view::WorldListSource> source_;
  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  view::ViewState view_;
  view::FrameStatus status_;
};

TEST_F(FrameViewChanged, AnIdleFrameChangesNothing) {
  renderer_->frame(view_, *source_, status_);
  EXPECT_FALSE(renderer_->renderer().view_changed());
}

TEST_F(FrameViewChanged, OpeningTheLogDialogIsAChange) {
  ASSERT_FALSE(view_.show_open_dialog);
  EXPECT_TRUE(press(view::keys::letter('O'), /*ctrl=*/true));
  EXPECT_TRUE(view_.show_open_dialog);
}

TEST_F(FrameViewChanged, AutoSelectIsAChangeEvenWithTheSameSelection) {
  view_.selected = view::nearest_to_ball(source_->world(0), std::nullopt);
  ASSERT_TRUE(view_.selected);
  renderer_->frame(view_, *source_, status_);
  const auto selected = view_.selected;
  EXPECT_TRUE(press(view::keys::letter('A')));
  EXPECT_TRUE(view_.auto_select);
  EXPECT_EQ(view_.selected, selected);
}

}  // namespace
}  // namespace fieldlens
