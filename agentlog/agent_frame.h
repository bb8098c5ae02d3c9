#pragma once
// librcsc agents write in their own frame (own goal at -x) on both sides; the server's frame is
// that frame turned by 180 degrees for the right team (agent-debug.md 3.5): points (x, y) ->
// (-x, -y), absolute angles +180, spans, radii and the neck unchanged. These turn what was read
// into the server's frame; for the left side they change nothing.
#include "agentlog/debug_message.h"
#include "agentlog/log_line.h"
#include "model/side.h"

namespace agentlog {

double normalize_degrees(double deg);  // into (-180, 180]

void to_server_frame(Shape& shape, model::Side side);
void to_server_frame(DebugView& view, model::Side side);

// The side a message's self token names ('l' / 'r'), if any.
std::optional<model::Side> side_of(const DebugView& view);

}  // namespace agentlog
