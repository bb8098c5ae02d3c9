#pragma once
// FIELDLENS_TRACE_VIEW=1: the window says on stderr where the field is drawn and when the
// selection or play/pause changes, so a test that drives the real window with X input can
// check what its clicks and keys did.
#include <optional>

#include "app/view/field_transform.h"
#include "app/view/view_state.h"

namespace fieldlens::gui {

class ViewTrace {
 public:
  explicit ViewTrace(bool on) : on_(on) {}
  // After each frame: "view: field viewport X Y W H" when it moved, "view: selected l9" /
  // "view: selected none", "view: playing" / "view: paused" when they changed.
  void after_frame(const view::ViewState& view, const view::Viewport& field);

 private:
  bool on_;
  bool first_ = true;
  view::Viewport field_;
  std::optional<model::PlayerRef> selected_;
  bool playing_ = false;
};

}  // namespace fieldlens::gui
