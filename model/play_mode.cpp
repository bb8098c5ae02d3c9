#include "model/play_mode.h"

#include <array>

namespace model {
namespace {

constexpr std::array<std::string_view, kPlayModeCount> kNames = {
    "",
    "before_kick_off",
    "time_over",
    "play_on",
    "kick_off_l",
    "kick_off_r",
    "kick_in_l",
    "kick_in_r",
    "free_kick_l",
    "free_kick_r",
    "corner_kick_l",
    "corner_kick_r",
    "goal_kick_l",
    "goal_kick_r",
    "goal_l",
    "goal_r",
    "drop_ball",
    "offside_l",
    "offside_r",
    "penalty_kick_l",
    "penalty_kick_r",
    "first_half_over",
    "pause",
    "human_judge",
    "foul_charge_l",
    "foul_charge_r",
    "foul_push_l",
    "foul_push_r",
    "foul_multiple_attack_l",
    "foul_multiple_attack_r",
    "foul_ballout_l",
    "foul_ballout_r",
    "back_pass_l",
    "back_pass_r",
    "free_kick_fault_l",
    "free_kick_fault_r",
    "catch_fault_l",
    "catch_fault_r",
    "indirect_free_kick_l",
    "indirect_free_kick_r",
    "penalty_setup_l",
    "penalty_setup_r",
    "penalty_ready_l",
    "penalty_ready_r",
    "penalty_taken_l",
    "penalty_taken_r",
    "penalty_miss_l",
    "penalty_miss_r",
    "penalty_score_l",
    "penalty_score_r",
    "illegal_defense_l",
    "illegal_defense_r",
};

}  // namespace

std::string_view play_mode_name(PlayMode mode) {
  const int id = static_cast<int>(mode);
  return id >= 0 && id < kPlayModeCount ? kNames[id] : std::string_view{};
}

std::optional<PlayMode> play_mode_from_name(std::string_view name) {
  for (int id = 1; id < kPlayModeCount; ++id)
    if (kNames[id] == name) return static_cast<PlayMode>(id);
  return std::nullopt;
}

std::optional<PlayMode> play_mode_from_id(int id) {
  if (id < 0 || id >= kPlayModeCount) return std::nullopt;
  return static_cast<PlayMode>(id);
}

std::optional<Side> play_mode_side(PlayMode mode) {
  const std::string_view name = play_mode_name(mode);
  if (name.size() < 2 || name[name.size() - 2] != '_') return std::nullopt;
  return side_from_char(name.back());
}

bool is_dead_ball(PlayMode mode) { return mode != PlayMode::PlayOn; }

}  // namespace model
