#pragma once
// Strings that came from outside (a log's team names and messages, a datagram, an error
// message quoting such bytes, a path) made safe where they leave the program. A text log
// is bytes: nothing says its strings are UTF-8 or free of escape sequences.
//   valid_utf8     for JSON, PNG text, ImGui: each ill-formed sequence becomes U+FFFD
//   terminal_safe  for the terminal, ImGui and window titles: valid_utf8 and every control
//                  character (C0, DEL, C1, bidi overrides, line separators) escaped
//   shortened      for a line of a panel: a long string cut at a character boundary
//   file_name_safe for a file name built from such a string
// The JSON writer every command uses is in safe_json.h.
#include <cstddef>
#include <string>
#include <string_view>

namespace text {

inline constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD";  // U+FFFD

bool is_valid_utf8(std::string_view bytes);

// One U+FFFD for each maximal subpart of an ill-formed sequence (Unicode 15 §3.9, "U+FFFD
// Substitution of Maximal Subparts", the WHATWG decoder's practice): "\xE2\x82" + "A" is
// U+FFFD A, "\xF0\x80\x80" three U+FFFD, a lone surrogate's 3 bytes three U+FFFD.
std::string valid_utf8(std::string_view bytes);

// valid_utf8, then control characters escaped so that printing the string cannot move the
// cursor, clear the screen, set the terminal's title or reorder text: \n \r \t as such, other
// C0 and DEL as \xNN (ESC is \x1b), C1 controls, U+061C, U+200E/F, U+2028..U+202E and
// U+2066..U+2069 as \uNNNN. Backslashes are kept as they are (the result is for reading,
// not for parsing back). Every output line the program writes keeps its own '\n'.
std::string terminal_safe(std::string_view bytes);

// At most `max_bytes` bytes of the valid UTF-8 `utf8`, cut at a character boundary, with
// "..." added when cut: a 10 kB team name must not push the scoreboard off the screen.
std::string shortened(std::string_view utf8, std::size_t max_bytes);

// A file name made from such a string: ASCII letters, digits and . _ - + kept, each run of
// anything else one '_', no leading '.' or '-' (no hidden file, "..", or option look-alike),
// at most `max_bytes` bytes; "unnamed" when nothing is left.
std::string file_name_safe(std::string_view name, std::size_t max_bytes = 64);

}  // namespace text
