#include "model/what_if.h"

#include <algorithm>
#include <cmath>

#include "model/degrees.h"
#include "model/player_state.h"

namespace model {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool valid_unum(int unum) { return unum >= 1 && unum <= kMaxPlayersPerSide; }

template <class T, class Pred>
void erase_if(std::vector<T>& v, Pred pred) {
  v.erase(std::remove_if(v.begin(), v.end(), pred), v.end());
}

}  // namespace

namespace {
PlayerEdit& edit_of(std::vector<PlayerEdit>& edits, PlayerRef player) {
  for (PlayerEdit& e : edits)
    if (e.player == player) return e;
  edits.push_back(PlayerEdit{player, {}, {}});
  return edits.back();
}
}  // namespace

bool WhatIfLayer::move_ball(const Vec2& position) {
  if (!finite(position)) return false;
  ball.position = position;
  return true;
}

bool WhatIfLayer::set_ball_velocity(const Vec2& velocity) {
  if (!finite(velocity)) return false;
  ball.velocity = velocity;
  return true;
}

bool WhatIfLayer::move_player(PlayerRef player, const Vec2& position) {
  if (!valid_unum(player.unum) || !finite(position)) return false;
  edit_of(players, player).position = position;
  return true;
}

bool WhatIfLayer::set_body(PlayerRef player, double body_deg) {
  if (!valid_unum(player.unum) || !std::isfinite(body_deg)) return false;
  edit_of(players, player).body_deg = wrap_degrees(body_deg);
  return true;
}

bool WhatIfLayer::add_player(Player player) {
  if (!valid_unum(player.unum) || !finite(player.position) || !finite(player.velocity) ||
      !std::isfinite(player.body_deg) || !std::isfinite(player.neck_deg))
    return false;
  player.state |= player_state::kStand;
  const PlayerRef ref = player.ref();
  erase_if(removed, [&](const PlayerRef& r) { return r == ref; });
  erase_if(players, [&](const PlayerEdit& e) { return e.player == ref; });
  erase_if(added, [&](const Player& p) { return p.ref() == ref; });
  added.push_back(std::move(player));
  return true;
}

bool WhatIfLayer::remove_player(PlayerRef player) {
  if (!valid_unum(player.unum)) return false;
  erase_if(players, [&](const PlayerEdit& e) { return e.player == player; });
  erase_if(added, [&](const Player& p) { return p.ref() == player; });
  if (std::find(removed.begin(), removed.end(), player) == removed.end())
    removed.push_back(player);
  return true;
}

WorldState WhatIfLayer::apply(const WorldState& base) const {
  WorldState world = base;
  if (ball.position) world.ball.position = *ball.position;
  if (ball.velocity) world.ball.velocity = *ball.velocity;
  for (const Player& p : added)
    if (valid_unum(p.unum)) world.player(p.side, p.unum) = p;
  for (const PlayerEdit& e : players) {
    if (!valid_unum(e.player.unum)) continue;
    Player& p = world.player(e.player.side, e.player.unum);
    if (e.position) p.position = *e.position;
    if (e.body_deg) p.body_deg = *e.body_deg;
  }
  for (const PlayerRef& r : removed)
    if (valid_unum(r.unum)) world.player(r.side, r.unum).state = 0;
  return world;
}

bool WhatIfLayer::is_edited(const ObjectRef& object) const {
  if (object.is_ball) return !ball.empty();
  const PlayerRef r = object.player;
  return std::any_of(players.begin(), players.end(),
                     [&](const PlayerEdit& e) { return e.player == r && !e.empty(); }) ||
         std::any_of(added.begin(), added.end(), [&](const Player& p) { return p.ref() == r; }) ||
         std::find(removed.begin(), removed.end(), r) != removed.end();
}

std::vector<ObjectRef> WhatIfLayer::edited_objects() const {
  std::vector<ObjectRef> out;
  if (!ball.empty()) out.push_back(ObjectRef::ball());
  const auto note = [&](PlayerRef r) {
    const ObjectRef o = ObjectRef::of(r);
    if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
  };
  for (const PlayerEdit& e : players)
    if (!e.empty()) note(e.player);
  for (const Player& p : added) note(p.ref());
  for (const PlayerRef& r : removed) note(r);
  return out;
}

void WhatIfLayer::reset(const ObjectRef& object) {
  if (object.is_ball) {
    ball = BallEdit{};
    return;
  }
  const PlayerRef r = object.player;
  erase_if(players, [&](const PlayerEdit& e) { return e.player == r; });
  erase_if(added, [&](const Player& p) { return p.ref() == r; });
  erase_if(removed, [&](const PlayerRef& x) { return x == r; });
}

EditHistory::EditHistory(std::size_t limit, WhatIfLayer initial)
    : limit_(std::max<std::size_t>(limit, 1)), current_(std::move(initial)) {}

bool EditHistory::commit(WhatIfLayer next) {
  if (next == current_) return false;
  undo_.push_back(std::move(current_));
  if (undo_.size() > limit_) undo_.erase(undo_.begin());
  current_ = std::move(next);
  redo_.clear();
  return true;
}

bool EditHistory::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current_));
  current_ = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool EditHistory::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current_));
  current_ = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

WorldState kickoff_world(const Formation& formation_l, const Formation& formation_r,
                         const FieldGeometry& field) {
  WorldState world;
  world.play_mode = PlayMode::KickOff_Left;
  world.ball = Ball{};
  for (Side side : {Side::Left, Side::Right}) {
    const Formation& formation = side == Side::Left ? formation_l : formation_r;
    const double sign = side == Side::Left ? -1.0 : 1.0;  // own half: x * sign > 0
    for (int unum = 1; unum <= kMaxPlayersPerSide; ++unum) {
      Player& p = world.player(side, unum);
      Vec2 home = home_position(unum, side, formation, field);
      if (home.x() * sign < 1.0) home.x() = sign * 1.0;
      p.position = home;
      p.velocity = Vec2::Zero();
      p.state = player_state::kStand | (unum == 1 ? player_state::kGoalie : 0u);
      p.body_deg = side == Side::Left ? 0.0 : 180.0;
      p.neck_deg = 0;
    }
  }
  return world;
}

}  // namespace model
