#pragma once
// One heterogeneous player type, as in `(player_type (id N) ...)`.
#include <vector>

namespace model {

struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 0.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;

  bool operator==(const PlayerType&) const = default;
};

// The server's default type (id 0) when no player_type was received.
inline PlayerType default_player_type() { return PlayerType{}; }

using PlayerTypes = std::vector<PlayerType>;  // indexed by id

}  // namespace model
