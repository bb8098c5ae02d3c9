#pragma once
// One-line reasons for the decisions, for the inspector, the CLI and logs, e.g.
// "S 0.031 < threshold 0.6; teammate 9 has S 0.048 and Believe 0.0016 >= 0.0004: pass to 9".
#include <string>
#include <string_view>

#include "model/world_decisions.h"

namespace model {

std::string_view action_name(OffensiveAction action);  // "shoot", "pass", "dribble", "hold"
std::string_view action_name(DefensiveAction action);  // "trace", "gradient", "home"
std::string_view role_name(DecisionRole role);         // "holder", "support", "defender"

std::string explain(const OffensiveDecision& decision);
std::string explain(const DefensiveDecision& decision);
std::string explain(const ShotEvaluation& support);
std::string explain(const PlayerDecision& decision);

// A number as the reasons print it: up to 3 significant digits ("0.031", "0.0004").
std::string format_number(double value);

}  // namespace model
