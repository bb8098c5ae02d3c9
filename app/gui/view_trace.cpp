#include "app/gui/view_trace.h"

#include <cstdio>

#include "imgui.h"

namespace fieldlens::gui {

void ViewTrace::after_frame(const view::ViewState& view, const view::Viewport& field) {
  if (!on_) return;
  if (first_ || field.origin != field_.origin || field.size != field_.size)
    std::fprintf(stderr, "view: field viewport %.0f %.0f %.0f %.0f\n", field.origin.x(), field.origin.y(), field.size.x(),
                 field.size.y());
  if (first_ || view.selected != selected_) {
    if (view.selected)
      std::fprintf(stderr, "view: selected %c%d\n", view.selected->side == model::Side::Left ? 'l' : 'r', view.selected->unum);
    else
      std::fprintf(stderr, "view: selected none\n");
  }
  if (first_ || view.playing != playing_) std::fprintf(stderr, "view: %s\n", view.playing ? "playing" : "paused");
  const bool text_input = ImGui::GetIO().WantTextInput;
  if (text_input != text_input_) std::fprintf(stderr, "view: text input %s\n", text_input ? "on" : "off");
  text_input_ = text_input;
  first_ = false;
  field_ = field;
  selected_ = view.selected;
  playing_ = view.playing;
}

void ViewTrace::presented(int framebuffer_width, int framebuffer_height) const {
  if (on_) std::fprintf(stderr, "view: presented %dx%d\n", framebuffer_width, framebuffer_height);
}

}  // namespace fieldlens::gui
