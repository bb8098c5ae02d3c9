#include "model/world_decisions.h"

#include "model/kick_ability.h"

namespace model {

const PlayerDecision* WorldDecisions::find(PlayerRef player) const {
  for (const PlayerDecision& d : players)
    if (d.player == player) return &d;
  return nullptr;
}

namespace {
std::optional<Side> kicking_side(const WorldState& world) {
  bool left = false, right = false;
  for (const Player& p : world.players) {
    if (!p.on_pitch() || !p.kicking()) continue;
    (p.side == Side::Left ? left : right) = true;
  }
  if (left == right) return std::nullopt;
  return left ? Side::Left : Side::Right;
}
}  // namespace

WorldDecisions decide_all(const WorldState& world, const FieldGeometry& field,
                          const PlayerTypes& types, const std::array<Formation, 2>& formations,
                          const ModelParams& params) {
  WorldDecisions out;
  out.possession = possession(world, kicking_side(world));
  if (!out.possession.side) return out;
  const Side attacking = *out.possession.side;
  out.holder = ball_holder(world, attacking, field, types);

  const std::vector<Vec2> defenders = on_pitch_positions(world, opponent(attacking));
  for (const Player& p : world.players) {
    if (!p.on_pitch() || p.unum < 1 || p.unum > kMaxPlayersPerSide) continue;
    PlayerDecision d;
    d.player = p.ref();
    if (p.side == attacking) {
      if (out.holder && out.holder->player == p.ref()) {
        d.role = DecisionRole::Holder;
        d.offense = offensive_decision(world, *out.holder, field, types, params);
      } else {
        d.role = DecisionRole::Support;
        d.support = evaluate_shot(p.position, attacking, kick_ability(p.type_id, types, params),
                                  defenders, field, params);
      }
    } else {
      d.role = DecisionRole::Defender;
      d.defense = defensive_decision(world, p, out.holder, formations[side_index(p.side)], field,
                                     params);
    }
    out.players.push_back(std::move(d));
  }
  return out;
}

}  // namespace model
