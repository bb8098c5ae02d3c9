#pragma once
// The UTF-8 decoding step shared by safe_text.cpp and safe_json.cpp (internal to text/).
#include <cstddef>
#include <string_view>

namespace text::detail {

struct Utf8Sequence {
  std::size_t length = 1;  // bytes used: the character, or the maximal subpart of a bad one
  bool valid = false;
  char32_t code_point = 0;  // when valid
};

// The sequence starting at `at` (< bytes.size()), by the ranges of Unicode's Table 3-7:
// no overlong forms, no surrogates, nothing past U+10FFFF.
inline Utf8Sequence next_utf8_sequence(std::string_view bytes, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return {1, true, lead};
  int follow = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the first continuation byte
  char32_t cp = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    follow = 1, cp = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    follow = 2, cp = lead & 0x0F;
    if (lead == 0xE0) low = 0xA0;   // overlong below U+0800
    if (lead == 0xED) high = 0x9F;  // surrogates U+D800..U+DFFF
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    follow = 3, cp = lead & 0x07;
    if (lead == 0xF0) low = 0x90;   // overlong below U+10000
    if (lead == 0xF4) high = 0x8F;  // past U+10FFFF
  } else {
    return {1, false, 0};  // a continuation byte, C0/C1 (overlong ASCII) or F5..FF
  }
  std::size_t length = 1;
  for (int k = 0; k < follow; ++k, ++length, low = 0x80, high = 0xBF) {
    if (at + length >= bytes.size()) return {length, false, 0};
    const unsigned char c = byte(at + length);
    if (c < low || c > high) return {length, false, 0};
    cp = (cp << 6) | (c & 0x3F);
  }
  return {length, true, cp};
}

// Characters a terminal acts on instead of showing (or that reorder what it shows).
inline bool is_control_character(char32_t cp) {
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F ||
         (cp >= 0x2028 && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

}  // namespace text::detail
