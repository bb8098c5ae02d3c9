#include "app/scene/scene_view.h"

#include "app/scene/embedded_formations.h"

namespace fieldlens::scene {

void show_scene(const Scene& scene, view::ViewState& view) {
  view.what_if.load(scene.what_if);
  view.params.d_unit = scene.params.d_unit;
  view.current = 0;
  view.playing = false;
  view.selected.reset();
  view.auto_select = false;
  if (scene.selection && !scene.selection->is_ball) view.selected = scene.selection->player;
  view.formations.reset();
  auto l = embedded_formation(scene.formation_l);
  auto r = embedded_formation(scene.formation_r);
  if (l && r) view.formations = std::array<model::Formation, 2>{std::move(l).value(), std::move(r).value()};
}

Scene scene_of_view(const view::ViewState& view, const model::WorldState& base, const model::FieldGeometry& field,
                    const model::PlayerTypes& types, SceneSource source) {
  Scene s;
  s.source = std::move(source);
  s.world = base;
  s.field = field;
  s.player_types = types;
  s.what_if = view.what_if.history().current();
  s.params.d_unit = view.params.d_unit;
  if (view.formations) {
    s.formation_l = (*view.formations)[0].name;
    s.formation_r = (*view.formations)[1].name;
  }
  if (view.selected) s.selection = model::ObjectRef::of(*view.selected);
  return s;
}

}  // namespace fieldlens::scene
