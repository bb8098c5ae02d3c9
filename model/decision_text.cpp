#include "model/decision_text.h"

#include <cstdio>

namespace model {

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

namespace {

std::string point_text(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g)", p.x(), p.y());
  return buf;
}

std::string cell_text(const ZoneCell& c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "[%d,%d]", c.column, c.row);
  return buf;
}

std::string why_no_pass(const OffensiveDecision& d) {
  const PassCandidate* best = nullptr;
  for (const PassCandidate& c : d.passes)
    if (c.better && (!best || c.shot.s > best->shot.s)) best = &c;
  if (!best) return "no teammate has a higher S";
  std::string text = "best teammate " + std::to_string(best->teammate.unum) + " has S " +
                     format_number(best->shot.s) + " but ";
  if (!best->trusted)
    return text + "Believe " + format_number(best->believe) + " < " +
           format_number(d.trust_threshold);
  return text + "sees no opponent";
}

}  // namespace

std::string_view action_name(OffensiveAction action) {
  switch (action) {
    case OffensiveAction::Shoot: return "shoot";
    case OffensiveAction::Pass: return "pass";
    case OffensiveAction::Dribble: return "dribble";
    case OffensiveAction::Hold: return "hold";
  }
  return "?";
}

std::string_view action_name(DefensiveAction action) {
  switch (action) {
    case DefensiveAction::Trace: return "trace";
    case DefensiveAction::Gradient: return "gradient";
    case DefensiveAction::Home: return "home";
  }
  return "?";
}

std::string_view role_name(DecisionRole role) {
  switch (role) {
    case DecisionRole::Holder: return "holder";
    case DecisionRole::Support: return "support";
    case DecisionRole::Defender: return "defender";
  }
  return "?";
}

std::string explain(const OffensiveDecision& d) {
  const std::string own = "S " + format_number(d.own.s);
  if (d.action == OffensiveAction::Shoot)
    return own + " >= threshold " + format_number(d.shoot_threshold) + ": shoot";
  std::string text = own + " < threshold " + format_number(d.shoot_threshold) + "; ";
  if (d.action == OffensiveAction::Pass) {
    const PassCandidate& c = d.passes[*d.chosen_pass];
    const std::string unum = std::to_string(c.teammate.unum);
    return text + "teammate " + unum + " has S " + format_number(c.shot.s) + " and Believe " +
           format_number(c.believe) + " >= " + format_number(d.trust_threshold) + ": pass to " +
           unum;
  }
  text += why_no_pass(d) + "; ";
  if (d.action == OffensiveAction::Dribble) {
    const DribbleCandidate& c = d.dribbles[*d.chosen_dribble];
    return text + "dribble point " + point_text(c.point) + " has S " + format_number(c.shot.s) +
           " > " + format_number(d.own.s) + ": dribble";
  }
  if (d.chosen_dribble)
    return text + "no dribble point beats it (best S " +
           format_number(d.dribbles[*d.chosen_dribble].shot.s) + "): hold";
  return text + "no dribble point inside the pitch: hold";
}

std::string explain(const DefensiveDecision& d) {
  std::string text;
  if (!d.opponent_holder) {
    text = "no opponent holder; ";
  } else {
    text = "opponent holder " + std::to_string(d.opponent_holder->unum) + " in zone " +
           cell_text(*d.holder_zone);
    if (d.holder_zone_distance == 0) return text + ", our main area: trace the ball";
    if (d.holder_zone_distance == 1)
      return text + ", 8-connected to our main area " + cell_text(d.home_zone) +
             ": trace the ball";
    text += ", outside our areas around " + cell_text(d.home_zone) + "; ";
  }
  if (d.action == DefensiveAction::Gradient)
    return text + "opponent attacking (ball in our half): move along grad D " +
           point_text(d.gradient) + " to " + point_text(d.target);
  return text + "opponent not attacking: go home " + point_text(d.target);
}

std::string explain(const ShotEvaluation& s) {
  return "support: S " + format_number(s.s) + " (d " + format_number(s.d) + ", alpha " +
         format_number(s.alpha) + ", xi " + std::to_string(s.interference.xi()) + ")";
}

std::string explain(const PlayerDecision& d) {
  if (d.offense) return explain(*d.offense);
  if (d.defense) return explain(*d.defense);
  if (d.support) return explain(*d.support);
  return "no decision";
}

}  // namespace model
