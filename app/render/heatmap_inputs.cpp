#include "app/render/heatmap_inputs.h"

#include "model/possession.h"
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
  const auto shooter = heatmap_shooter(world, field, types, selected);
  if (!shooter) return std::nullopt;
  const model::Player& p = world.player(shooter->side, shooter->unum);
  model::ModelParams params;
  params.d_unit = d_unit;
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

}  // namespace fieldlens::render
