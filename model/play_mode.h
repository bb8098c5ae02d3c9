#pragma once
// rcssserver's play modes: the integer ids of `(pm N)` in monitor shows and the names
// of `(playmode T name)` in game logs (enum PlayMode / PLAYMODE_STRINGS, src/types.h).
#include <optional>
#include <string_view>

#include "model/side.h"

namespace model {

enum class PlayMode : int {
  Null = 0, BeforeKickOff, TimeOver, PlayOn, KickOff_Left, KickOff_Right, KickIn_Left,
  KickIn_Right, FreeKick_Left, FreeKick_Right, CornerKick_Left, CornerKick_Right,
  GoalKick_Left, GoalKick_Right, AfterGoal_Left, AfterGoal_Right, DropBall, OffSide_Left,
  OffSide_Right, PenaltyKick_Left, PenaltyKick_Right, FirstHalfOver, Pause, Human,
  Foul_Charge_Left, Foul_Charge_Right, Foul_Push_Left, Foul_Push_Right,
  Foul_MultipleAttacker_Left, Foul_MultipleAttacker_Right, Foul_BallOut_Left,
  Foul_BallOut_Right, Back_Pass_Left, Back_Pass_Right, Free_Kick_Fault_Left,
  Free_Kick_Fault_Right, CatchFault_Left, CatchFault_Right, IndFreeKick_Left,
  IndFreeKick_Right, PenaltySetup_Left, PenaltySetup_Right, PenaltyReady_Left,
  PenaltyReady_Right, PenaltyTaken_Left, PenaltyTaken_Right, PenaltyMiss_Left,
  PenaltyMiss_Right, PenaltyScore_Left, PenaltyScore_Right, Illegal_Defense_Left,
  Illegal_Defense_Right,
};

inline constexpr int kPlayModeCount = 52;  // PM_MAX

// The server's name, e.g. "kick_off_l"; "" for Null. Out-of-range ids give "".
std::string_view play_mode_name(PlayMode mode);
std::optional<PlayMode> play_mode_from_name(std::string_view name);
std::optional<PlayMode> play_mode_from_id(int id);

// The side named by a mode's _l/_r suffix, if it has one.
std::optional<Side> play_mode_side(PlayMode mode);
// True for every mode in which the ball is dead and one side restarts play or the
// game is stopped (everything but play_on).
bool is_dead_ball(PlayMode mode);

}  // namespace model
