#include "model/kick_ability.h"

#include <algorithm>

namespace model {

double max_kick_power_rate(const PlayerTypes& types) {
  if (types.empty()) return default_player_type().kick_power_rate;
  double best = types.front().kick_power_rate;
  for (const PlayerType& t : types) best = std::max(best, t.kick_power_rate);
  return best;
}

KickAbility kick_ability(int type_id, const PlayerTypes& types, const ModelParams& params) {
  if (params.kick_override) return *params.kick_override;
  const double f_max = max_kick_power_rate(types);
  for (const PlayerType& t : types)
    if (t.id == type_id) return {t.kick_power_rate, f_max};
  return {f_max, f_max};
}

}  // namespace model
