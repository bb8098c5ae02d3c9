#pragma once
// The pitch menu's referee controls as monitor commands (protocol doc §5): a drop ball or a
// free kick for either side at the clicked point (dispfoul), a yellow or red card for a
// player (dispcard).
#include <optional>
#include <string>

#include "model/player.h"
#include "model/vec2.h"

namespace fieldlens::view {

enum class RefereeCall { DropBall, FreeKickLeft, FreeKickRight, YellowCard, RedCard };

// The command for `call` at `at` (field metres) or for `player` (cards); nullopt when the call
// needs a player and there is none, or the point is not finite.
std::optional<std::string> referee_command(RefereeCall call, const model::Vec2& at,
                                           const std::optional<model::PlayerRef>& player);

}  // namespace fieldlens::view
