#include "app/render/heatmap_inputs.h"

#include <cmath>

#include "model/evaluation.h"
#include "model/interference.h"
#include "model/possession.h"
#include "model/visual_angle.h"
#include "model/kick_ability.h"
#include "model/model_params.h"

namespace fieldlens::render {

std::optional<model::PlayerRef> heatmap_shooter(const model::WorldState& world,
                                                const model::FieldGeometry& field,
                                                const model::PlayerTypes& types,
                                                std::optional<model::PlayerRef> selected) {
  if (selected && selected->unum >= 1 && selected->unum <= model::kMaxPlayersPerSide &&
      world.player(selected->side, selected->unum).on_pitch())
    return selected;
  const model::Possession possession = model::possession(world);
  if (!possession.side) return std::nullopt;
  const auto holder = model::ball_holder(world, *possession.side, field, types);
  if (!holder) return std::nullopt;
  return holder->player;
}

std::optional<HeatmapInputs> heatmap_inputs(const model::WorldState& world,
                                            const model::FieldGeometry& field,
                                            const model::PlayerTypes& types,
                                            std::optional<model::PlayerRef> selected,
                                            double d_unit) {
  model::ModelParams params;
  params.d_unit = d_unit;
  return heatmap_inputs(world, field, types, selected, params);
}

std::optional<HeatmapInputs> heatmap_inputs(const model::WorldState& world,
                                            const model::FieldGeometry& field,
                                            const model::PlayerTypes& types,
                                            std::optional<model::PlayerRef> selected,
                                            const model::ModelParams& params) {
  const auto shooter = heatmap_shooter(world, field, types, selected);
  if (!shooter) return std::nullopt;
  const model::Player& p = world.player(shooter->side, shooter->unum);
  HeatmapInputs in;
  in.shooter = *shooter;
  in.goal_x = model::attacked_goal_x(field, shooter->side);
  const model::GoalPosts posts = model::goal_posts(field, in.goal_x);
  in.post1 = posts.first;
  in.post2 = posts.second;
  in.pitch_length = field.pitch_length;
  in.pitch_width = field.pitch_width;
  const model::KickAbility kick = model::kick_ability(p.type_id, types, params);
  in.f = kick.f;
  in.f_max = kick.f_max;
  in.d_unit = params.d_unit;
  in.press_radius = params.press_radius;
  in.count_triangle = params.xi_triangle_rule;
  in.count_press = params.xi_press_rule;
  for (const model::Player& o : world.side_players(model::opponent(shooter->side)))
    if (o.on_pitch()) in.opponents.push_back(o.position);
  return in;
}

std::optional<HeatmapInputs> xg_heatmap_inputs(const model::WorldState& world, const model::FieldGeometry& field,
                                               const model::PlayerTypes& types,
                                               std::optional<model::PlayerRef> selected,
                                               const model::ModelParams& params, const model::XgModel& xg) {
  auto in = heatmap_inputs(world, field, types, selected, params);
  if (!in) return in;
  in->xg = true;
  in->xg_model = xg;
  in->goalie = model::xg_shooter(world, in->shooter.side, params).goalie;
  return in;
}

model::XgShooter xg_shooter_of(const HeatmapInputs& in) {
  model::XgShooter s;
  s.attacking = in.shooter.side;
  s.opponents = in.opponents;
  s.goalie = in.goalie;
  s.goalie_reach = in.goalie_reach;
  s.params.d_unit = in.d_unit;
  s.params.press_radius = in.press_radius;
  s.params.xi_triangle_rule = in.count_triangle;
  s.params.xi_press_rule = in.count_press;
  return s;
}

model::FieldGeometry heatmap_field_geometry(const HeatmapInputs& in) {
  model::FieldGeometry field;
  field.pitch_length = in.pitch_length;
  field.pitch_width = in.pitch_width;
  field.goal_width = std::abs(in.post2.y() - in.post1.y());
  return field;
}

model::Side defending_side(const model::WorldState& world, std::optional<model::PlayerRef> selected) {
  const model::Possession p = model::possession(world);
  if (p.side) return model::opponent(*p.side);
  return selected ? selected->side : model::Side::Left;
}

HeatmapInputs defensive_inputs(const model::FieldGeometry& field, model::Side side, const model::ModelParams& params) {
  HeatmapInputs in;
  in.shooter = model::PlayerRef{side, 0};
  in.goal_x = model::own_goal_x(field, side);
  const model::GoalPosts posts = model::goal_posts(field, in.goal_x);
  in.post1 = posts.first;
  in.post2 = posts.second;
  in.pitch_length = field.pitch_length;
  in.pitch_width = field.pitch_width;
  in.d_unit = params.d_unit;
  in.count_triangle = in.count_press = false;
  in.defensive = true;
  return in;
}

HeatmapReadout heatmap_readout(const HeatmapInputs& in, const model::Vec2& point) {
  HeatmapReadout r;
  const model::GoalPosts posts{in.post1, in.post2};
  r.d = model::goal_line_distance(point.x(), in.goal_x, in.d_unit);
  r.alpha = model::visual_angle(point, posts);
  if (in.defensive) {
    r.value = model::defensive(r.d, r.alpha);
    return r;
  }
  if (in.xg) {
    const model::ShotSample s = model::xg_sample_at(point, heatmap_field_geometry(in), xg_shooter_of(in));
    r.value = model::xg_probability(in.xg_model, s);
    r.in_triangle = model::interference(point, posts, in.opponents, xg_shooter_of(in).params).in_triangle;
    r.pressing = s.xi - r.in_triangle;
    r.open_angle = s.open_angle;
    return r;
  }
  model::ModelParams params;
  params.d_unit = in.d_unit;
  params.press_radius = in.press_radius;
  params.xi_triangle_rule = in.count_triangle;
  params.xi_press_rule = in.count_press;
  const model::Interference xi = model::interference(point, posts, in.opponents, params);
  r.in_triangle = xi.in_triangle;
  r.pressing = xi.pressing;
  r.value = model::shooting_success(r.d, r.alpha, in.f, in.f_max, xi.xi());
  return r;
}

}  // namespace fieldlens::render
