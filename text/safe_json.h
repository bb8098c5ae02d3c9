#pragma once
// The one JSON writer of fieldlens' outputs (command output, scene files): never throws on a
// string that is not UTF-8 (nlohmann's dump does, and that aborted `fieldlens info --json` on a
// damaged log). Each ill-formed sequence becomes U+FFFD, as text::valid_utf8 does; control
// characters that JSON leaves raw (DEL, C1, bidi overrides, U+2028/9) are written as \uNNNN,
// so the same value also prints safely to a terminal.
#include <nlohmann/json.hpp>
#include <string>

namespace text {

std::string json_dump(const nlohmann::json& value, int indent = -1);

}  // namespace text
