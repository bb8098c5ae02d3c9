#pragma once
// Damaged copies of a real log's text, made at test time from a fixture (never committed):
//   hostile_strings_log  the (team ..) lines' names and added (msg ..) lines hold invalid UTF-8,
//                        NUL (messages only: a name is an atom), control characters and 10 kB
//   cut_and_flip         issue #13's damage: a random cut, then 1-40 random byte flips
// and the check every output of a command must pass on a terminal.
#include <cstddef>
#include <random>
#include <regex>
#include <string>
#include <string_view>

namespace fieldlens::test {

using namespace std::string_literals;

// A team name may hold any byte but the S-expression delimiters (space, NUL, tab, CR, LF,
// \f, \v, parentheses, quote). These set the terminal's title, clear the screen, send a C1
// CSI, reverse the text direction, and are not UTF-8 (a stray C3, FF, a surrogate).
inline const std::string kHostileLeftName = "\x1b]0;pwned\x07L\xff\xc3\x1b[2J\xc2\x9b" "31m\xe2\x80\xae" "eman";
inline const std::string kHostileRightName = std::string(10000, 'R') + "\xed\xa0\x80";
// A message is quoted: NUL and anything but a newline.
inline const std::string kHostileMessage = "\x1b[31mred\0nul\xfe\x9b\x1b]2;t\x07"s + std::string(10000, 'm');

// `text` with every (team T L R ...) line's names replaced and hostile (msg ..) lines added
// after each (playmode ..) line.
inline std::string hostile_strings_log(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 64 * 1024);
  const std::regex team(R"(^\(team (\d+) \S+ \S+ (.*)$)");
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    std::smatch m;
    if (line.rfind("(team ", 0) == 0 && std::regex_match(line, m, team)) {
      out += "(team " + m[1].str() + " " + kHostileLeftName + " " + kHostileRightName + " " + m[2].str() + "\n";
    } else {
      out += line + "\n";
    }
    if (line.rfind("(playmode ", 0) == 0) {
      const std::size_t space = line.find(' ', 10);
      out += "(msg " + line.substr(10, space - 10) + " 1 \"" + kHostileMessage + "\")\n";
    }
  }
  return out;
}

// A random cut (keeping at least a tenth) and 1-40 bytes set to random values.
inline std::string cut_and_flip(std::string_view text, std::mt19937_64& rng) {
  const std::size_t keep = text.size() / 10 + rng() % (text.size() - text.size() / 10 + 1);
  std::string out(text.substr(0, keep));
  const int flips = 1 + static_cast<int>(rng() % 40);
  for (int k = 0; k < flips && !out.empty(); ++k) out[rng() % out.size()] = static_cast<char>(rng());
  return out;
}

// What a terminal would show, not act on: valid UTF-8, no C0 control but '\n', no DEL, no C1,
// no bidi override. Empty when clean, else what is wrong and where.
inline std::string terminal_fault(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char b = static_cast<unsigned char>(s[i]);
    if (b < 0x80) {
      if ((b < 0x20 && b != '\n') || b == 0x7F) return "raw control byte " + std::to_string(b) + " at " + std::to_string(i);
      ++i;
      continue;
    }
    std::size_t n = b >= 0xF0 && b <= 0xF4 ? 4 : b >= 0xE0 ? 3 : b >= 0xC2 && b <= 0xDF ? 2 : 0;
    if (n == 0 || i + n > s.size()) return "invalid UTF-8 at " + std::to_string(i);
    char32_t cp = b & (n == 2 ? 0x1F : n == 3 ? 0x0F : 0x07);
    for (std::size_t k = 1; k < n; ++k) {
      const unsigned char c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xC0) != 0x80) return "invalid UTF-8 at " + std::to_string(i);
      cp = (cp << 6) | (c & 0x3F);
    }
    const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
    if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return "invalid UTF-8 at " + std::to_string(i);
    if (cp <= 0x9F || cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x2028 && cp <= 0x202E) ||
        (cp >= 0x2066 && cp <= 0x2069))
      return "control character U+" + std::to_string(static_cast<unsigned>(cp)) + " at " + std::to_string(i);
    i += n;
  }
  return {};
}

}  // namespace fieldlens::test
