#include "app/render/pitch_control_inputs.h"

#include <algorithm>
#include <array>
#include <cmath>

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

Rgb diverging_colour(double p) {
  // ColorBrewer's RdBu, five stops, blue (defending) to red (attacking).
  static constexpr std::array<Rgb, 5> kStops = {Rgb{0.020f, 0.188f, 0.380f}, Rgb{0.263f, 0.576f, 0.765f},
                                                Rgb{0.969f, 0.969f, 0.969f}, Rgb{0.839f, 0.376f, 0.302f},
                                                Rgb{0.404f, 0.000f, 0.122f}};
  const double t = std::clamp(p, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const float f = static_cast<float>(t - k);
  const Rgb& a = kStops[static_cast<std::size_t>(k)];
  const Rgb& b = kStops[static_cast<std::size_t>(k + 1)];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

}  // namespace fieldlens::render
