#pragma once
// The measuring tool (Shift+right drag over the pitch): the line dragged, and what the
// readout beside it says (model/measure.h computes the numbers).
#include <optional>
#include <string>
#include <vector>

#include "model/measure.h"
#include "model/player.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::view {

struct MeasureLine {
  model::Vec2 from = model::Vec2::Zero();  // field metres
  model::Vec2 to = model::Vec2::Zero();
  bool operator==(const MeasureLine&) const = default;
};

struct MeasureReadout {
  double distance = 0;
  double direction_deg = 0;
  std::optional<int> ball_cycles;  // kicked at ball_speed_max; none: it stops short
  double ball_speed_max = 0;
  double first_speed = 0;          // to stop at the end point
  // The selected player (on the pitch), from where he stands to the end point.
  std::optional<model::PlayerRef> player;
  int player_type = 0;
  double player_distance = 0;
  std::optional<int> player_cycles;
};

MeasureReadout measure(const MeasureLine& line, const model::MotionParams& params, const model::WorldState& world,
                       const model::PlayerTypes& types, const std::optional<model::PlayerRef>& selected);

// The readout's lines: "12.3 m, -45 deg", "ball: 5 cycles at 3.0; stops there from 0.74",
// "l9 (type 2): 11 cycles to run 10.2 m".
std::vector<std::string> measure_text(const MeasureReadout& readout);

}  // namespace fieldlens::view
