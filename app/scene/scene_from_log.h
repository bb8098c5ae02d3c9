#pragma once
// A scene from one show of a recorded or live timeline (File > Save scene in a replay,
// `fieldlens decide LOG --cycle N --save-scene FILE`): the show as the base world, the
// game's field and player types, no edits yet.
#include <cstddef>
#include <string>

#include "app/scene/scene_file.h"
#include "monitor/timeline.h"

namespace fieldlens::scene {

// `index` must be < timeline.size(). `log_path` empty: the source kind is "sample".
Scene scene_from_show(const monitor::Timeline& timeline, std::size_t index,
                      const std::string& log_path);

}  // namespace fieldlens::scene
