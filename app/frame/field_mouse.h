#pragma once
// The mouse over the field: the wheel zooms about the cursor (turns a dragged player's body),
// a right or middle drag pans, a Shift+right drag measures, a right click opens the field menu, a left click selects the
// player under it and a left drag moves a player or the ball in the what-if layer.
#include <optional>

#include "app/ui/panels.h"
#include "app/view/field_transform.h"
#include "app/view/view_state.h"
#include "model/field_geometry.h"
#include "model/world_state.h"

namespace fieldlens::frame {

class FieldMouse {
 public:
  // Once a frame, after the keys; `world` is the shown world (edits applied).
  void handle(view::ViewState& view, const model::FieldGeometry& field, const view::Viewport& viewport,
              const model::WorldState& world);
  // Where the right click that opened the field menu was, and the player under it.
  ui::FieldMenuTarget menu_target() const { return {field_menu_at_, field_menu_player_}; }

 private:
  bool measure(view::ViewState& view, const view::FieldTransform& t, const model::Vec2& mouse, bool over_field);

  bool dragging_field_ = false;
  bool measuring_ = false;    // Shift+right drag in progress
  bool press_moved_ = false;  // the left button moved since it went down
  model::Vec2 field_menu_at_ = model::Vec2::Zero();
  std::optional<model::PlayerRef> field_menu_player_;
};

}  // namespace fieldlens::frame
