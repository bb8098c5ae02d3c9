#pragma once
// f and f_max of Model 1 from the heterogeneous player types (model-spec "f, f_max").
#include "model/model_params.h"
#include "model/player_type.h"

namespace model {

// The largest kick_power_rate over the game's types; the default type's when there are none.
double max_kick_power_rate(const PlayerTypes& types);

// f = the kick_power_rate of `type_id`, f_max = the game's largest; an unknown type gets
// f = f_max. `params.kick_override`, when set, wins.
KickAbility kick_ability(int type_id, const PlayerTypes& types, const ModelParams& params);

}  // namespace model
