#include "text/safe_json.h"

#include <cstdio>

#include "text/safe_text.h"
#include "text/utf8_sequence.h"

namespace text {

std::string json_dump(const nlohmann::json& value, int indent) {
  const std::string dumped = value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
  // Now valid UTF-8 with C0 escaped; outside strings JSON is ASCII, so every control
  // character left is inside a string, where \uNNNN means the same character.
  std::string out;
  out.reserve(dumped.size());
  for (std::size_t at = 0; at < dumped.size();) {
    const unsigned char c = static_cast<unsigned char>(dumped[at]);
    if (c < 0x7F) {
      out += static_cast<char>(c);
      ++at;
      continue;
    }
    const auto seq = detail::next_utf8_sequence(dumped, at);
    if (seq.valid && detail::is_control_character(seq.code_point)) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(seq.code_point));
      out += buf;
    } else if (seq.valid) {
      out.append(dumped, at, seq.length);
    } else {
      out += kReplacementCharacter;  // not reached: the replace handler left none
    }
    at += seq.length;
  }
  return out;
}

}  // namespace text
