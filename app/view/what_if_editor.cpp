#include "app/view/what_if_editor.h"

#include <cmath>

#include "app/view/picking.h"

namespace fieldlens::view {

void WhatIfEditor::begin_drag(const model::ObjectRef& object, const model::Vec2& grab,
                              const model::WorldState& world) {
  end_drag();
  const model::Vec2 at = object.is_ball ? world.ball.position
                                        : world.player(object.player.side, object.player.unum).position;
  if (!std::isfinite(at.x()) || !std::isfinite(at.y()) || !std::isfinite(grab.x()) || !std::isfinite(grab.y()))
    return;
  dragging_ = object;
  grab_offset_ = at - grab;
  body_deg_ = object.is_ball ? 0 : world.player(object.player.side, object.player.unum).body_deg;
  pending_ = history_.current();
}

void WhatIfEditor::drag_to(const model::Vec2& at) {
  if (!dragging_ || !pending_) return;
  const model::Vec2 target = at + grab_offset_;
  const bool moved = dragging_->is_ball ? pending_->move_ball(target) : pending_->move_player(dragging_->player, target);
  if (moved) changed();
}

void WhatIfEditor::rotate(double delta_deg) {
  if (!dragging_ || !pending_ || dragging_->is_ball) return;
  if (pending_->set_body(dragging_->player, body_deg_ + delta_deg)) {
    body_deg_ += delta_deg;
    changed();
  }
}

void WhatIfEditor::end_drag() {
  if (pending_) history_.commit(std::move(*pending_));
  pending_.reset();
  dragging_.reset();
}

void WhatIfEditor::reset_all() {
  end_drag();
  if (history_.commit(model::WhatIfLayer{})) changed();
}

void WhatIfEditor::reset(const model::ObjectRef& object) {
  end_drag();
  model::WhatIfLayer next = history_.current();
  next.reset(object);
  if (history_.commit(std::move(next))) changed();
}

bool WhatIfEditor::add(model::Player player) {
  end_drag();
  model::WhatIfLayer next = history_.current();
  if (!next.add_player(std::move(player)) || !history_.commit(std::move(next))) return false;
  changed();
  return true;
}

bool WhatIfEditor::remove(model::PlayerRef player) {
  end_drag();
  model::WhatIfLayer next = history_.current();
  if (!next.remove_player(player) || !history_.commit(std::move(next))) return false;
  changed();
  return true;
}

model::Player new_player(model::PlayerRef ref, const model::Vec2& at) {
  model::Player p;
  p.side = ref.side;
  p.unum = ref.unum;
  p.state = model::player_state::kStand | (ref.unum == 1 ? model::player_state::kGoalie : 0u);
  p.position = at;
  p.body_deg = ref.side == model::Side::Left ? 0.0 : 180.0;
  return p;
}

bool WhatIfEditor::undo() {
  end_drag();
  const bool done = history_.undo();
  if (done) changed();
  return done;
}

bool WhatIfEditor::redo() {
  end_drag();
  const bool done = history_.redo();
  if (done) changed();
  return done;
}

void WhatIfEditor::load(model::WhatIfLayer layer) {
  pending_.reset();
  dragging_.reset();
  history_ = model::EditHistory(history_.limit(), std::move(layer));
  changed();
}

std::optional<model::ObjectRef> pick_object(const model::WorldState& world, const FieldTransform& transform,
                                            const model::Vec2& screen_point, double ball_pixels,
                                            double player_pixels) {
  const auto player = pick_player(world, transform, screen_point, player_pixels);
  const double ball = (transform.to_screen(world.ball.position) - screen_point).norm();
  if (ball <= ball_pixels) {
    // The ball at a player's feet: whichever centre is nearer the pointer.
    if (!player) return model::ObjectRef::ball();
    const model::Vec2 at = transform.to_screen(world.player(player->side, player->unum).position);
    if (ball < (at - screen_point).norm()) return model::ObjectRef::ball();
  }
  if (player) return model::ObjectRef::of(*player);
  return std::nullopt;
}

}  // namespace fieldlens::view
