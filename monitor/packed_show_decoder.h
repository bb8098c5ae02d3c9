#pragma once
// The hot path of log loading: a show line in exactly the layout rcssserver writes to a log
// (single spaces, the ball, then every player l1..l11 r1..r11, no (pm ..) / (tm ..)) decoded
// straight into the timeline's packed record. The line is first cut into tokens in one SIMD
// pass (show_line_tokens.h); each token is then checked and each number read at its known
// place as a fixed-point integer (show_number_scan.h; no double, no WorldState in between),
// so no number waits for the one before it. Any other form returns false
// and the caller takes the general path (fast_decode_show, then decode_show). Where this
// takes a line, the record is the one that packing fast_decode_show's WorldState gives,
// byte for byte (tests/monitor/test_packed_show_decoder.cpp).
#include <string_view>

#include "monitor/compact_show.h"
#include "monitor/show_store.h"

namespace monitor {

// Fills everything of `out` but sub_step, play_mode and teams (the timeline's to set),
// adding to `store`'s attribute and counter-base dictionaries as needed.
bool decode_log_show_packed(std::string_view line, detail::ShowStore& store, detail::PackedShow& out);

}  // namespace monitor
