#pragma once
// Where the offside line of a side's attackers lies (Law 11 as rcssserver applies it): an
// attacker is offside when nearer the opponents' goal line than the ball and the second-last
// opponent, in the opponents' half.
#include "model/side.h"
#include "model/world_state.h"

namespace model {

// The x of the line for `attacking`'s players: the furthest of the ball, the second-last
// on-pitch opponent (the goalie counts) and the half-way line, in `attacking`'s direction.
double offside_line_x(const WorldState& world, Side attacking);

}  // namespace model
