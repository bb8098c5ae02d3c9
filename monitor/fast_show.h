#pragma once
// The hot path of log loading: a show in exactly the layout rcssserver prints, scanned
// with a pointer in one pass. Anything unexpected returns false and the caller falls
// back to decode_show, which accepts every form and reports the error; on success the
// result is bit-identical to decode_show's.
#include <array>
#include <string_view>

#include "model/world_state.h"

namespace monitor {

bool fast_decode_show(std::string_view text, model::WorldState& out, model::PlayMode play_mode,
                      const std::array<model::Team, 2>& teams, bool& had_play_mode, bool& had_teams);

}  // namespace monitor
