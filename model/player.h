#pragma once
// One player as a show describes it. Angles in degrees as the server prints them
// (names say so); everything else in metres, metres/cycle and the server's units.
#include <array>
#include <cstdint>
#include <optional>

#include "model/player_state.h"
#include "model/side.h"
#include "model/vec2.h"

namespace model {

struct PlayerRef {
  Side side = Side::Left;
  int unum = 0;
  bool operator==(const PlayerRef&) const = default;
};

// Order of the `(c ...)` counters in a v5 show.
enum class Counter : int {
  Kick, Dash, Turn, Catch, Move, TurnNeck, ChangeView, Say, Tackle, PointTo, AttentionTo,
  ChangeFocus, Count
};

struct Player {
  Side side = Side::Left;
  int unum = 0;  // 1..11
  int type_id = 0;
  uint32_t state = 0;  // player_state bits; 0 = slot empty / off the pitch
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double body_deg = 0;
  double neck_deg = 0;  // relative to the body
  std::optional<Vec2> point_to;  // only while the arm points
  bool view_high = true;
  double view_width_deg = 90;
  double focus_dist = 0;     // v5 (fp ..)
  double focus_dir_deg = 0;  // v5 (fp ..)
  double stamina = 8000;
  double effort = 1;
  double recovery = 1;
  double stamina_capacity = -1;  // v4+; -1 when the show had none
  std::optional<PlayerRef> attention_to;  // (f side unum)
  std::array<int, static_cast<int>(Counter::Count)> counters{};

  bool on_pitch() const { return (state & player_state::kStand) != 0; }
  bool is_goalie() const { return (state & player_state::kGoalie) != 0; }
  bool kicking() const { return (state & player_state::kKick) != 0; }
  bool tackling() const { return (state & player_state::kTackle) != 0; }
  PlayerRef ref() const { return {side, unum}; }
  // Where the player looks: body + neck.
  double face_deg() const { return body_deg + neck_deg; }

  bool operator==(const Player&) const = default;
};

}  // namespace model
