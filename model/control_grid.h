#pragma once
// Dominance and pitch control over a field grid in single precision, vectorised: the fields
// the window draws (docs/pitch-control.md "The grid"). The formulas of reach_time.cpp and
// pitch_control.cpp; per tile of kControlTile x kControlTile texels a player is skipped where
// even his fastest time (a straight run at full speed to the tile's nearest point) is no better
// than the latest his side's best can be there (a half turn, then a run from standing to its far
// corner), which changes neither side's best: as arrival_at's skip, exact.
#include <span>
#include <vector>

#include "model/pitch_control.h"

namespace model {

enum class ControlValue {
  Margin,       // t_right - t_left, cycles (dominance)
  Probability,  // P(attacking controls), the logistic of the attacking side's lead
};

inline constexpr int kControlTile = 16;

struct ControlGridRequest {
  double pitch_length = 105, pitch_width = 68;
  int width = 105, height = 68;  // texels; texel (i, j)'s centre as FieldGrid::centre
  ControlValue value = ControlValue::Probability;
  Side attacking = Side::Left;
  double scale = kPitchControlScale;  // cycles; not positive: kPitchControlScale
};

// The values into `out` (row-major, row j at y = -pitch_width/2 + (j + 0.5) * pitch_width / height),
// resized to width x height. At most 22 runners are read, as the shader does.
void control_grid(std::span<const SideRunner> runners, const ControlGridRequest& request, std::vector<float>& out);

}  // namespace model
