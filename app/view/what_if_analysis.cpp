#include "app/view/what_if_analysis.h"

#include "model/decision_text.h"
#include "model/evaluation.h"
#include "model/kick_ability.h"
#include "model/visual_angle.h"

namespace fieldlens::view {

std::optional<PlayerAnalysis> analyse_player(const model::WorldState& world, const model::FieldGeometry& field,
                                             const model::PlayerTypes& types, model::PlayerRef player,
                                             double d_unit, const std::array<model::Formation, 2>* formations) {
  if (player.unum < 1 || player.unum > model::kMaxPlayersPerSide) return std::nullopt;
  const model::Player& p = world.player(player.side, player.unum);
  if (!p.on_pitch()) return std::nullopt;
  model::ModelParams params;
  params.d_unit = d_unit;
  PlayerAnalysis a;
  const auto opponents = model::on_pitch_positions(world, model::opponent(p.side));
  a.shot = model::evaluate_shot(p.position, p.side, model::kick_ability(p.type_id, types, params), opponents,
                                field, params);
  const double own_x = model::own_goal_x(field, p.side);
  a.own_d = model::goal_line_distance(p.position.x(), own_x, d_unit);
  a.own_alpha = model::visual_angle(p.position, model::goal_posts(field, own_x));
  a.defensive = model::defensive(a.own_d, a.own_alpha);
  a.paper_gradient = model::paper_gradient(a.own_d, a.own_alpha);
  a.field_gradient = model::field_gradient(p.position, field, own_x, d_unit);
  if (!formations) return a;
  const model::WorldDecisions all = model::decide_all(world, field, types, *formations, params);
  if (all.holder) {
    a.holder = all.holder->player;
    // Believe weighs a teammate's message (Model 3): only the holder's own side hears it.
    if (all.holder->player.side == player.side && !(all.holder->player == player)) {
      const model::Player& h = world.player(all.holder->player.side, all.holder->player.unum);
      a.believe = model::believe((h.position - p.position).norm());
      a.trusted = model::trusted(*a.believe, params.trust_threshold);
    }
  }
  if (const model::PlayerDecision* d = all.find(player)) {
    a.decision = *d;
    a.reason = model::explain(*d);
  }
  return a;
}

}  // namespace fieldlens::view
