#include "app/gui/scene_requests.h"

#include "app/scene/scene_view.h"
#include "app/view/game_loading.h"

namespace fieldlens::gui {

void open_scene(GameSession& session, view::ViewState& view, const scene::Scene& scene, std::string label) {
  session.open_world(scene.world, scene.field, scene.player_types, std::move(label));
  scene::show_scene(scene, view);
}

std::string open_sandbox(GameSession& session, view::ViewState& view, const std::string& left,
                         const std::string& right) {
  const scene::Scene s = scene::sandbox_scene(left, right);
  std::size_t on_pitch = 0;
  for (const model::Player& p : s.world.players) on_pitch += p.on_pitch();
  if (on_pitch == 0) return "no sandbox with formations " + left + " and " + right;
  open_scene(session, view, s, "sandbox " + left + " vs " + right);
  return {};
}

std::string open_scene(GameSession& session, view::ViewState& view, const std::string& path) {
  auto loaded = scene::load_scene_file(path);
  if (!loaded) return loaded.error();
  open_scene(session, view, loaded.value(), path);
  return {};
}

std::string save_scene(const GameSession& session, const view::ViewState& view, const std::string& path) {
  const view::ShowSource& source = session.source();
  if (source.size() == 0) return "nothing to save: no show yet";
  const std::size_t index = std::min(view.current, source.size() - 1);
  scene::SceneSource from;
  const std::string label = session.label();
  if (label.rfind("sandbox", 0) == 0) {
    from.kind = "sandbox";
  } else {
    from.kind = label == view::sample_name() ? "sample" : "log";
    from.log_path = label;
    from.cycle = session.timeline().key(index).cycle;
    from.sub_step = session.timeline().key(index).sub_step;
  }
  const scene::Scene s =
      scene::scene_of_view(view, source.world(index), source.geometry(), source.player_types(), std::move(from));
  return scene::save_scene_file(s, path);
}

void forget_what_if(view::ViewState& view) {
  view.what_if.load({});
  view.formations.reset();
  view.selected.reset();
  view.auto_select = false;
}

}  // namespace fieldlens::gui
