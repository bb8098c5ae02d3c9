// How the window draws and presents each frame around a size change (app/gui/present_plan.h):
// the driver is made to take a new size before the frame is drawn, that frame is drawn whole and
// swapped, the next one is drawn whole too, and only then do partial presents resume.
#include <gtest/gtest.h>

#include "app/gui/present_plan.h"

namespace fieldlens::gui {
namespace {

constexpr FramebufferSize k1280x800{1280, 800}, k1600x1000{1600, 1000}, k900x560{900, 560};

TEST(PresentPlan, TheFirstFrameIsDrawnWholeAndCopied) {
  const PresentPlan plan = plan_present({}, k1280x800, /*exposed=*/false, /*partial=*/true);
  EXPECT_TRUE(plan.draw);
  EXPECT_TRUE(plan.full);
  EXPECT_TRUE(plan.new_size);
  EXPECT_FALSE(plan.revalidate_first);  // nothing to show again yet
  EXPECT_FALSE(plan.swap);
}

TEST(PresentPlan, AnUnchangedWindowPresentsOnlyWhatChanged) {
  const PresentPlan plan = plan_present({k1280x800, false}, k1280x800, false, true);
  EXPECT_TRUE(plan.draw);
  EXPECT_FALSE(plan.full);
  EXPECT_FALSE(plan.new_size);
  EXPECT_FALSE(plan.revalidate_first);
  EXPECT_FALSE(plan.swap);
}

TEST(PresentPlan, ANewSizeSwapsBeforeAndAfterAWholeFrame) {
  for (const FramebufferSize now : {k1600x1000, k900x560, FramebufferSize{1, 1}}) {
    const PresentPlan plan = plan_present({k1280x800, false}, now, /*exposed=*/true, true);
    EXPECT_TRUE(plan.draw);
    EXPECT_TRUE(plan.full);
    EXPECT_TRUE(plan.new_size);
    EXPECT_TRUE(plan.revalidate_first);
    EXPECT_TRUE(plan.swap);
  }
}

TEST(PresentPlan, SizesOneAfterAnotherSwapOnlyOnceEach) {
  // A drag: the last frame's swap already made the driver read the size again.
  const PresentPlan plan = plan_present({k1600x1000, true}, k900x560, true, true);
  EXPECT_TRUE(plan.full);
  EXPECT_FALSE(plan.revalidate_first);
  EXPECT_TRUE(plan.swap);
}

TEST(PresentPlan, TheFrameAfterASwapIsDrawnWholeAndCopied) {
  const PresentPlan plan = plan_present({k900x560, true}, k900x560, false, true);
  EXPECT_TRUE(plan.full);
  EXPECT_FALSE(plan.new_size);
  EXPECT_FALSE(plan.revalidate_first);
  EXPECT_FALSE(plan.swap);
  // and then partial again
  EXPECT_FALSE(plan_present({k900x560, plan.swap}, k900x560, false, true).full);
}

TEST(PresentPlan, AnExposedWindowIsDrawnWholeWithoutASwap) {
  const PresentPlan plan = plan_present({k1280x800, false}, k1280x800, /*exposed=*/true, true);
  EXPECT_TRUE(plan.full);
  EXPECT_FALSE(plan.revalidate_first);
  EXPECT_FALSE(plan.swap);
}

TEST(PresentPlan, NoPixelsNothingDrawn) {
  for (const FramebufferSize now : {FramebufferSize{0, 0}, FramebufferSize{1280, 0}, FramebufferSize{0, 800}}) {
    for (const bool partial : {true, false}) {
      const PresentPlan plan = plan_present({k1280x800, false}, now, true, partial);
      EXPECT_FALSE(plan.draw);
      EXPECT_FALSE(plan.swap);
      EXPECT_FALSE(plan.revalidate_first);
    }
  }
}

TEST(PresentPlan, WithoutPartialPresentsEveryFrameIsWholeAndSwapped) {
  for (const LastPresent last : {LastPresent{}, LastPresent{k1280x800, true}, LastPresent{k900x560, true}}) {
    const PresentPlan plan = plan_present(last, k1280x800, false, /*partial=*/false);
    EXPECT_TRUE(plan.full);
    EXPECT_TRUE(plan.swap);
    EXPECT_FALSE(plan.revalidate_first);  // every swap does it
  }
}

}  // namespace
}  // namespace fieldlens::gui
