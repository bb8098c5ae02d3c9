#include "app/render/pitch_control_inputs.h"

#include <algorithm>
#include <cmath>

#include "app/render/field_layers.h"

namespace fieldlens::render {

PitchControlInputs pitch_control_inputs(const model::WorldState& world, const model::FieldGeometry& field,
                                        const model::PlayerTypes& types, ControlField which) {
  PitchControlInputs in;
  in.field = which;
  model::ReachParams params;
  params.ball_size = field.ball_size;
  in.runners = model::side_runners(world, types, params);
  in.attacking = model::attacking_side(world);
  in.pitch_length = field.pitch_length;
  in.pitch_width = field.pitch_width;
  return in;
}

PitchControlReadout pitch_control_readout(const PitchControlInputs& in, const model::Vec2& point) {
  PitchControlReadout r;
  r.arrival = model::arrival_at(in.runners, point);
  if (r.arrival.first >= 0) r.first = in.runners[static_cast<std::size_t>(r.arrival.first)].player;
  r.value = in.field == ControlField::Dominance ? r.arrival.margin()
                                                : model::control_probability(r.arrival, in.attacking, in.scale);
  return r;
}

double pitch_control_value(const PitchControlInputs& in, const model::Vec2& point) {
  return pitch_control_readout(in, point).value;
}

namespace {

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  const auto f = static_cast<float>(t);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

Rgb rgb_of(ImU32 c) {
  return {static_cast<float>((c >> IM_COL32_R_SHIFT) & 0xFF) / 255.0f,
          static_cast<float>((c >> IM_COL32_G_SHIFT) & 0xFF) / 255.0f,
          static_cast<float>((c >> IM_COL32_B_SHIFT) & 0xFF) / 255.0f};
}

}  // namespace

ControlColours control_colours(ControlField field, double opacity) {
  const Rgb grass{kFieldGrass[0], kFieldGrass[1], kFieldGrass[2]};
  ControlColours c;
  if (field == ControlField::PitchControl) {
    const Rgb white{0.969f, 0.969f, 0.969f}, red{0.698f, 0.094f, 0.169f}, blue{0.129f, 0.400f, 0.675f};
    c.level = 0.5;
    c.gain = 2;
    c.near_above = c.near_below = mix(grass, white, opacity);
    c.far_above = mix(grass, red, opacity);
    c.far_below = mix(grass, blue, opacity);
  } else {
    const Rgb left = rgb_of(team_colour(model::Side::Left, false)), right = rgb_of(team_colour(model::Side::Right, false));
    c.level = 0;
    c.gain = 0.1;
    c.near_above = mix(grass, left, 0.35 * opacity);
    c.far_above = mix(grass, left, opacity);
    c.near_below = mix(grass, right, 0.35 * opacity);
    c.far_below = mix(grass, right, opacity);
  }
  return c;
}

Rgb control_colour(const ControlColours& c, double value) {
  const double x = value - c.level;
  const double t = std::clamp(std::abs(x) * c.gain, 0.0, 1.0);
  return x > 0 ? mix(c.near_above, c.far_above, t) : mix(c.near_below, c.far_below, t);
}

}  // namespace fieldlens::render
