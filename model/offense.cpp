#include "model/offense.h"

#include <cmath>
#include <numbers>

#include "model/degrees.h"
#include "model/evaluation.h"
#include "model/kick_ability.h"

namespace model {
namespace {

bool inside_pitch(const Vec2& p, const FieldGeometry& field) {
  return std::abs(p.x()) <= field.pitch_length / 2 && std::abs(p.y()) <= field.pitch_width / 2;
}

}  // namespace

bool sees_an_opponent(const Player& viewer, const WorldState& world) {
  for (const Player& o : world.side_players(opponent(viewer.side))) {
    if (!o.on_pitch()) continue;
    const Vec2 to = o.position - viewer.position;
    if (to.squaredNorm() == 0) return true;
    const double dir_deg = std::atan2(to.y(), to.x()) * 180 / std::numbers::pi;
    if (std::abs(wrap_degrees(dir_deg - viewer.face_deg())) <= viewer.view_width_deg / 2) return true;
  }
  return false;
}

OffensiveDecision offensive_decision(const WorldState& world, const BallHolder& holder,
                                     const FieldGeometry& field, const PlayerTypes& types,
                                     const ModelParams& params) {
  const Side side = holder.player.side;
  const Player& me = world.player(side, holder.player.unum);
  const std::vector<Vec2> opponents = on_pitch_positions(world, opponent(side));
  const KickAbility my_kick = kick_ability(me.type_id, types, params);

  OffensiveDecision out;
  out.holder = holder;
  out.shoot_threshold = params.shoot_threshold;
  out.trust_threshold = params.trust_threshold;
  out.own = evaluate_shot(me.position, side, my_kick, opponents, field, params);
  out.target = me.position;

  for (const Player& mate : world.side_players(side)) {
    if (!mate.on_pitch() || mate.unum == me.unum) continue;
    PassCandidate c;
    c.teammate = mate.ref();
    c.shot = evaluate_shot(mate.position, side, kick_ability(mate.type_id, types, params),
                           opponents, field, params);
    c.distance = (mate.position - me.position).norm();
    c.believe = believe(c.distance);
    c.trusted = trusted(c.believe, params.trust_threshold);
    c.sees_opponent = sees_an_opponent(mate, world);
    c.better = c.shot.s > out.own.s;
    out.passes.push_back(c);
  }

  const int n = std::max(params.dribble_directions, 0);
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * std::numbers::pi * i / n;
    DribbleCandidate c;
    c.point = me.position + params.dribble_radius * Vec2(std::cos(angle), std::sin(angle));
    c.inside_pitch = inside_pitch(c.point, field);
    if (c.inside_pitch) c.shot = evaluate_shot(c.point, side, my_kick, opponents, field, params);
    out.dribbles.push_back(c);
    if (c.inside_pitch &&
        (!out.chosen_dribble || c.shot.s > out.dribbles[*out.chosen_dribble].shot.s))
      out.chosen_dribble = out.dribbles.size() - 1;
  }

  for (std::size_t i = 0; i < out.passes.size(); ++i) {
    if (!out.passes[i].eligible()) continue;
    if (!out.chosen_pass || out.passes[i].shot.s > out.passes[*out.chosen_pass].shot.s)
      out.chosen_pass = i;
  }

  if (out.own.s >= params.shoot_threshold) {
    out.action = OffensiveAction::Shoot;
    out.target = Vec2(out.own.goal_x, 0);
  } else if (out.chosen_pass) {
    out.action = OffensiveAction::Pass;
    out.target = out.passes[*out.chosen_pass].shot.point;
  } else if (out.chosen_dribble && out.dribbles[*out.chosen_dribble].shot.s > out.own.s) {
    out.action = OffensiveAction::Dribble;
    out.target = out.dribbles[*out.chosen_dribble].point;
  } else {
    out.action = OffensiveAction::Hold;
  }
  return out;
}

}  // namespace model
