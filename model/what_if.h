#pragma once
// The what-if layer: edits over a recorded or live world that never change the recording.
// The GUI drags / rotates / adds / removes through WhatIfLayer, shows apply(base) to every
// overlay and decision, and draws ghosts at base positions for edited_objects(); each
// finished gesture (drag released, rotate done, add, remove, reset) is one
// EditHistory::commit, so Ctrl+Z / Ctrl+Y step gesture by gesture.
#include <cstddef>
#include <optional>
#include <vector>

#include "model/formation.h"
#include "model/world_state.h"

namespace model {

// The ball, or one player slot.
struct ObjectRef {
  bool is_ball = true;
  PlayerRef player;  // only when !is_ball

  static ObjectRef ball() { return {}; }
  static ObjectRef of(PlayerRef p) { return {false, p}; }
  bool operator==(const ObjectRef&) const = default;
};

struct BallEdit {
  std::optional<Vec2> position;
  std::optional<Vec2> velocity;
  bool empty() const { return !position && !velocity; }
  bool operator==(const BallEdit&) const = default;
};

// Edits of a player the base world has (or an added one).
struct PlayerEdit {
  PlayerRef player;
  std::optional<Vec2> position;
  std::optional<double> body_deg;
  bool empty() const { return !position && !body_deg; }
  bool operator==(const PlayerEdit&) const = default;
};

struct WhatIfLayer {
  BallEdit ball;
  std::vector<PlayerEdit> players;  // at most one per player, in edit order
  std::vector<Player> added;        // whole players put on the pitch (slot replaced)
  std::vector<PlayerRef> removed;   // slots taken off the pitch

  // Setters refuse non-finite values and unums outside 1..11 (return false, no change).
  bool move_ball(const Vec2& position);
  bool set_ball_velocity(const Vec2& velocity);
  bool move_player(PlayerRef player, const Vec2& position);
  bool set_body(PlayerRef player, double body_deg);  // wrapped into (-180, 180]
  // Puts `player` on the pitch in its slot (state gets kStand); undoes a removal.
  bool add_player(Player player);
  // Takes the slot off the pitch; drops its edits and any added player there.
  bool remove_player(PlayerRef player);

  // The edited world: base with added players, then moves / bodies, then removals.
  WorldState apply(const WorldState& base) const;

  bool empty() const { return ball.empty() && players.empty() && added.empty() && removed.empty(); }
  bool is_edited(const ObjectRef& object) const;
  std::vector<ObjectRef> edited_objects() const;  // ball first, then players in edit order
  void reset(const ObjectRef& object);            // drops every edit of that object
  void reset_all() { *this = WhatIfLayer{}; }

  bool operator==(const WhatIfLayer&) const = default;
};

// Undo / redo of whole layer states, at most `limit` undo steps (the oldest go first).
class EditHistory {
 public:
  explicit EditHistory(std::size_t limit = 200, WhatIfLayer initial = {});

  const WhatIfLayer& current() const { return current_; }
  // Makes `next` current; the old state becomes undoable, the redo list is dropped.
  // Returns false (and records nothing) when `next` equals the current state.
  bool commit(WhatIfLayer next);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  bool undo();
  bool redo();
  std::size_t undo_depth() const { return undo_.size(); }
  std::size_t redo_depth() const { return redo_.size(); }
  std::size_t limit() const { return limit_; }

 private:
  std::size_t limit_;
  WhatIfLayer current_;
  std::vector<WhatIfLayer> undo_;  // oldest first
  std::vector<WhatIfLayer> redo_;  // next redo last
};

// The sandbox: both teams on the pitch at their formation home positions pulled into
// their own half (kick-off positions, at least 1 m behind the centre line), unum 1 the
// goalie, everyone facing the opponent goal, the ball at the centre spot, kick_off_l.
WorldState kickoff_world(const Formation& formation_l, const Formation& formation_r,
                         const FieldGeometry& field);

}  // namespace model
