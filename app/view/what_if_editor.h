#pragma once
// The what-if editing state of the view: the committed layers (EditHistory) and the gesture
// in progress (a drag, with wheel rotation while it lasts). The timeline is never touched:
// the frame shows layer().apply(base world) to every layer, overlay and panel.
#include <cstdint>
#include <optional>

#include "app/view/field_transform.h"
#include "model/what_if.h"

namespace fieldlens::view {

class WhatIfEditor {
 public:
  // The layer shown now: the gesture in progress over the committed one.
  const model::WhatIfLayer& layer() const { return pending_ ? *pending_ : history_.current(); }
  const model::EditHistory& history() const { return history_; }
  // Bumped by every change of layer(); what the frame compares to see an edit.
  std::uint64_t revision() const { return revision_; }
  bool empty() const { return layer().empty(); }

  // Drag: `object` picked at field point `grab` in `world` (the edited world shown).
  void begin_drag(const model::ObjectRef& object, const model::Vec2& grab, const model::WorldState& world);
  // The pointer is at field point `at`: the object moves by the same offset as at the grab.
  void drag_to(const model::Vec2& at);
  // Turns a dragged player's body by `delta_deg` (no effect on the ball).
  void rotate(double delta_deg);
  // Ends the gesture: one EditHistory step when it changed anything.
  void end_drag();
  std::optional<model::ObjectRef> dragging() const { return dragging_; }

  // Each is one undo step (ends a drag in progress first).
  void reset_all();
  void reset(const model::ObjectRef& object);
  bool undo();
  bool redo();
  // Puts `player` on the pitch in its slot (an empty one, or over who stands there).
  bool add(model::Player player);
  // Takes the slot off the pitch (the recording keeps it: the layer hides it).
  bool remove(model::PlayerRef player);
  // Replaces everything (a scene file's edits): history starts afresh from `layer`.
  void load(model::WhatIfLayer layer);

 private:
  void changed() { ++revision_; }
  model::EditHistory history_;
  std::optional<model::WhatIfLayer> pending_;
  std::optional<model::ObjectRef> dragging_;
  model::Vec2 grab_offset_ = model::Vec2::Zero();  // object position - grab point
  double body_deg_ = 0;                             // the dragged player's body now
  std::uint64_t revision_ = 0;
};

// A player to add at `at`: standing, facing the goal its side attacks, default type; unum 1
// is the goalie.
model::Player new_player(model::PlayerRef ref, const model::Vec2& at);

// The object under `screen_point` in `world`: the nearest on-pitch player within
// `player_pixels` (pick_player), or the ball when it is within `ball_pixels` and nearer.
std::optional<model::ObjectRef> pick_object(const model::WorldState& world, const FieldTransform& transform,
                                            const model::Vec2& screen_point, double ball_pixels,
                                            double player_pixels);

}  // namespace fieldlens::view
