#include "app/scene/scene_from_log.h"

namespace fieldlens::scene {

Scene scene_from_show(const monitor::Timeline& timeline, std::size_t index,
                      const std::string& log_path) {
  Scene s;
  const monitor::ShowKey key = timeline.key(index);
  s.source = {log_path.empty() ? "sample" : "log", log_path, key.cycle, key.sub_step};
  s.world = timeline.world(index);
  const monitor::GameParams params = timeline.params();
  s.field = params.geometry;
  s.player_types = params.player_types;
  return s;
}

}  // namespace fieldlens::scene
