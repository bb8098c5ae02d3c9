#pragma once
// The Analysis panel's click on a shot, carried out on the view: the timeline at the kick,
// playback stopped, the shooter selected (auto-select off, or it would move on), the heatmap
// on. The log stays as it is: the host opens the shot's log first when another is shown.
#include <cstddef>
#include <optional>

#include "app/view/frame_status.h"
#include "app/view/show_source.h"
#include "app/view/view_state.h"

namespace fieldlens::view {

// The kick's show in `source`: jump.show when it is there at jump.cycle, else the first show
// of jump.cycle (none while the source does not hold that cycle yet).
std::optional<std::size_t> shot_show(const ShowSource& source, const ShotJump& jump);

// False (the view unchanged) while `source` does not hold the shot's cycle.
bool jump_to_shot(ViewState& view, const ShowSource& source, const ShotJump& jump);

}  // namespace fieldlens::view
