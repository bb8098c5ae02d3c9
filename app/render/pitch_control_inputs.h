#pragma once
// What the dominance and pitch-control overlays depend on, taken from one shown world (what-if
// edits applied): every player's runner (docs/pitch-control.md) and the attacking side. A pure
// function of the world, so the GPU pass reruns only when this value changes.
#include <optional>
#include <vector>

#include "model/field_geometry.h"
#include "model/pitch_control.h"
#include "model/player_type.h"
#include "model/world_state.h"

namespace fieldlens::render {

enum class ControlField { Dominance, PitchControl };

struct PitchControlInputs {
  ControlField field = ControlField::PitchControl;
  std::vector<model::SideRunner> runners;  // on the pitch, left then right (at most 22)
  model::Side attacking = model::Side::Left;
  double scale = model::kPitchControlScale;
  double pitch_length = 105;
  double pitch_width = 68;
  double cell = 0.1;  // metres per texel: the heatmap's kHeatmapCell, kHeatmapCellPlaying while playing
  double opacity = 0.85;

  bool operator==(const PitchControlInputs&) const = default;
};

PitchControlInputs pitch_control_inputs(const model::WorldState& world, const model::FieldGeometry& field,
                                        const model::PlayerTypes& types, ControlField which);

// The field at one point in double precision, as the hover readout shows it.
struct PitchControlReadout {
  model::Arrival arrival;
  std::optional<model::PlayerRef> first;  // the player there first
  double value = 0;  // the margin (dominance, cycles, positive: left first) or P(attacking controls)
};
PitchControlReadout pitch_control_readout(const PitchControlInputs& inputs, const model::Vec2& point);

// The value the texel at the field point `point` holds (the CPU reference of the shader).
double pitch_control_value(const PitchControlInputs& inputs, const model::Vec2& point);

// The diverging colour map of pitch control (P = 0: defending, 0.5: white, 1: attacking), as
// shaders/pitch_control.frag computes it; rgb in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
};
Rgb diverging_colour(double p);

}  // namespace fieldlens::render
