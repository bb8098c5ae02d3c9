#include "app/view/measure_tool.h"

#include <cstdio>

namespace fieldlens::view {

MeasureReadout measure(const MeasureLine& line, const model::MotionParams& params, const model::WorldState& world,
                       const model::PlayerTypes& types, const std::optional<model::PlayerRef>& selected) {
  MeasureReadout r;
  r.distance = (line.to - line.from).norm();
  r.direction_deg = model::direction_deg(line.from, line.to);
  r.ball_speed_max = params.ball_speed_max;
  r.ball_cycles = model::ball_cycles_to_travel(r.distance, params.ball_speed_max, params.ball_decay);
  r.first_speed = model::ball_first_speed_to_stop(r.distance, params.ball_decay);
  if (selected && world.player(selected->side, selected->unum).on_pitch()) {
    const model::Player& p = world.player(selected->side, selected->unum);
    const bool known = p.type_id >= 0 && static_cast<std::size_t>(p.type_id) < types.size();
    const model::PlayerType type = known ? types[static_cast<std::size_t>(p.type_id)] : model::default_player_type();
    r.player = selected;
    r.player_type = known ? p.type_id : 0;
    r.player_distance = (line.to - p.position).norm();
    r.player_cycles = model::player_cycles_to_run(r.player_distance, type, params);
  }
  return r;
}

std::vector<std::string> measure_text(const MeasureReadout& r) {
  std::vector<std::string> out;
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.2f m, %.1f deg", r.distance, r.direction_deg);
  out.emplace_back(buf);
  if (r.ball_cycles)
    std::snprintf(buf, sizeof buf, "ball: %d cycles at %.2f", *r.ball_cycles, r.ball_speed_max);
  else
    std::snprintf(buf, sizeof buf, "ball: out of reach at %.2f", r.ball_speed_max);
  out.emplace_back(buf);
  std::snprintf(buf, sizeof buf, "first speed to stop there: %.3f%s", r.first_speed,
                r.first_speed > r.ball_speed_max ? " (over ball_speed_max)" : "");
  out.emplace_back(buf);
  if (r.player) {
    const char side = r.player->side == model::Side::Left ? 'l' : 'r';
    if (r.player_cycles)
      std::snprintf(buf, sizeof buf, "%c%d (type %d): %d cycles to run %.2f m", side, r.player->unum, r.player_type,
                    *r.player_cycles, r.player_distance);
    else
      std::snprintf(buf, sizeof buf, "%c%d (type %d): cannot run %.2f m", side, r.player->unum, r.player_type,
                    r.player_distance);
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace fieldlens::view
