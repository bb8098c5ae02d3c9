#pragma once
// FIELDLENS_TRACE_VIEW=1: the window says on stderr where the field is drawn and when the
// selection or play/pause changes, so a test that drives the real window with X input can
// check what its clicks and keys did (and when a text box has the keyboard, so it knows when
// typing can start), and when it presented a whole frame at a new size.
#include <optional>

#include "app/view/field_transform.h"
#include "app/view/view_state.h"

namespace fieldlens::gui {

class ViewTrace {
 public:
  explicit ViewTrace(bool on) : on_(on) {}
  // After each frame: "view: field viewport X Y W H" when it moved, "view: selected l9" /
  // "view: selected none", "view: playing" / "view: paused", "view: text input on" / "off"
  // (ImGui's WantTextInput: a text box takes typed characters) when they changed.
  void after_frame(const view::ViewState& view, const view::Viewport& field);
  // After a frame presented whole at a new size or after an expose: "view: presented 1600x1000"
  // (a test then reads the window's pixels back from X).
  void presented(int framebuffer_width, int framebuffer_height) const;

 private:
  bool on_;
  bool first_ = true;
  view::Viewport field_;
  std::optional<model::PlayerRef> selected_;
  bool playing_ = false;
  bool text_input_ = false;
};

}  // namespace fieldlens::gui
