#include "app/gui/present_plan.h"

namespace fieldlens::gui {

PresentPlan plan_present(const LastPresent& last, FramebufferSize now, bool exposed, bool partial) {
  PresentPlan plan;
  if (now.empty()) {
    plan.draw = false;
    return plan;
  }
  plan.new_size = now != last.size;
  if (!partial) {
    plan.full = plan.swap = true;
    return plan;
  }
  // The first frame needs neither: the driver reads the size when the context is made current
  // and at its first draw, and its copy shows the whole frame.
  const bool resized = plan.new_size && !last.size.empty();
  plan.revalidate_first = resized && !last.swapped;
  // A swap puts the back buffer whole, at the size the driver gave it, so it cannot ask X for
  // pixels outside it even when the window changed again meanwhile (a drag); and the driver
  // reads the size once more before the next frame.
  plan.swap = resized;
  plan.full = exposed || plan.new_size || last.swapped;
  return plan;
}

}  // namespace fieldlens::gui
