#include "app/cli/decision_json.h"

#include <string>

#include "model/decision_text.h"
#include "model/evaluation.h"
#include "model/kick_ability.h"
#include "model/visual_angle.h"

namespace fieldlens::cli {
namespace {

using nlohmann::json;

json point(const model::Vec2& p) { return json::array({p.x(), p.y()}); }

json pass_candidate(const model::PassCandidate& c) {
  return {{"kind", "pass"},
          {"unum", c.teammate.unum},
          {"point", point(c.shot.point)},
          {"s", c.shot.s},
          {"distance", c.distance},
          {"believe", c.believe},
          {"trusted", c.trusted},
          {"sees_opponent", c.sees_opponent},
          {"better", c.better},
          {"eligible", c.eligible()}};
}

json dribble_candidate(const model::DribbleCandidate& c) {
  json out = {{"kind", "dribble"}, {"point", point(c.point)}, {"inside_pitch", c.inside_pitch}};
  out["s"] = c.inside_pitch ? json(c.shot.s) : json(nullptr);
  return out;
}

}  // namespace

json decisions_to_json(const model::WorldState& world, const model::WorldDecisions& decisions,
                       const model::FieldGeometry& field, const model::PlayerTypes& types,
                       const model::ModelParams& params) {
  json out;
  out["cycle"] = world.cycle;
  out["play_mode"] = std::string(model::play_mode_name(world.play_mode));
  out["possession"] = decisions.possession.side ? json(side_text(*decisions.possession.side))
                                                : json(nullptr);
  out["ball"] = point(world.ball.position);
  if (decisions.holder) {
    const model::BallHolder& h = *decisions.holder;
    out["ball_holder"] = {{"side", side_text(h.player.side)},
                          {"unum", h.player.unum},
                          {"can_kick", h.can_kick},
                          {"ball_distance", h.ball_distance}};
  } else {
    out["ball_holder"] = nullptr;
  }

  json players = json::array();
  for (const model::PlayerDecision& d : decisions.players) {
    const model::Player& p = world.player(d.player.side, d.player.unum);
    // The attacked goal's values: the decision's own evaluation where it has one.
    model::ShotEvaluation shot;
    if (d.offense)
      shot = d.offense->own;
    else if (d.support)
      shot = *d.support;
    else
      shot = model::evaluate_shot(p.position, p.side, model::kick_ability(p.type_id, types, params),
                                  model::on_pitch_positions(world, model::opponent(p.side)),
                                  field, params);
    double defensive = 0;
    if (d.defense) {
      defensive = d.defense->defensive;
    } else {
      const double own_x = model::own_goal_x(field, p.side);
      defensive = model::defensive(model::goal_line_distance(p.position.x(), own_x, params.d_unit),
                                   model::visual_angle(p.position, model::goal_posts(field, own_x)));
    }

    json j = {{"side", side_text(p.side)},
              {"unum", p.unum},
              {"x", p.position.x()},
              {"y", p.position.y()},
              {"d", shot.d},
              {"alpha", shot.alpha},
              {"xi", shot.interference.xi()},
              {"f", shot.kick.f},
              {"fmax", shot.kick.f_max},
              {"shooting_success", shot.s},
              {"defensive", defensive},
              {"role", std::string(model::role_name(d.role))}};
    j["pass_to"] = nullptr;
    j["target"] = nullptr;
    if (d.offense) {
      const model::OffensiveDecision& o = *d.offense;
      j["decision"] = std::string(model::action_name(o.action));
      j["target"] = point(o.target);
      if (o.action == model::OffensiveAction::Pass && o.chosen_pass)
        j["pass_to"] = o.passes[*o.chosen_pass].teammate.unum;
      json candidates = json::array();
      for (const auto& c : o.passes) candidates.push_back(pass_candidate(c));
      for (const auto& c : o.dribbles) candidates.push_back(dribble_candidate(c));
      j["candidates"] = std::move(candidates);
    } else if (d.defense) {
      j["decision"] = std::string(model::action_name(d.defense->action));
      j["target"] = point(d.defense->target);
    } else {
      j["decision"] = "support";
    }
    j["reason"] = model::explain(d);
    players.push_back(std::move(j));
  }
  out["players"] = std::move(players);
  return out;
}

std::string side_text(model::Side s) { return std::string(1, model::side_char(s)); }

}  // namespace fieldlens::cli
