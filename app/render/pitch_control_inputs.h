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

// Metres per texel: 0.2 m paused (525 x 340), 0.4 m while playing or dragging (263 x 170, the
// heatmap's playing grid; ~3.5 screen pixels a texel at 1280x800, the colours and the boundary
// interpolated between texel centres). On the CPU grid (ControlSource) the playing grid is ~0.7 ms
// a show; the shader on llvmpipe took ~6 ms for it, which is why it ran at 1 m before.
inline constexpr double kPitchControlCell = 0.2;
inline constexpr double kPitchControlCellPlaying = 0.4;

struct PitchControlInputs {
  ControlField field = ControlField::PitchControl;
  std::vector<model::SideRunner> runners;  // on the pitch, left then right (at most 22)
  model::Side attacking = model::Side::Left;
  double scale = model::kPitchControlScale;
  double pitch_length = 105;
  double pitch_width = 68;
  double cell = kPitchControlCell;  // kPitchControlCellPlaying while playing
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

// The overlays' colour maps over the grass, as shaders/pitch_control.frag computes them
// (rgb in [0, 1]): value v is coloured mix(near, far, clamp(|v - level| * gain, 0, 1)), with the
// pair of the side of the level v is on.
struct Rgb {
  float r = 0, g = 0, b = 0;
};
struct ControlColours {
  double level = 0.5, gain = 2;
  Rgb near_above, far_above, near_below, far_below;
};
// Pitch control: white at 0.5, the attacking side's red towards 1 and the defending side's blue
// towards 0 (ColorBrewer RdBu's ends). Dominance: the first side's team colour (left above 0),
// 35 % of it at margin 0, all of it at 10 cycles. `opacity` over the grass.
ControlColours control_colours(ControlField field, double opacity);
Rgb control_colour(const ControlColours& colours, double value);

}  // namespace fieldlens::render
