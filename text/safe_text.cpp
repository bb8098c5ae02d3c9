#include "text/safe_text.h"

#include <cstdio>

#include "text/utf8_sequence.h"

namespace text {
namespace {

using detail::next_utf8_sequence;

bool plain_ascii(unsigned char c) { return c >= 0x20 && c < 0x7F; }

void append_escape(std::string& out, char32_t cp) {
  switch (cp) {
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  char buf[8];
  if (cp < 0x80)
    std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(cp));
  else
    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(cp));
  out += buf;
}

}  // namespace

bool is_valid_utf8(std::string_view bytes) {
  for (std::size_t at = 0; at < bytes.size();) {
    if (static_cast<unsigned char>(bytes[at]) < 0x80) {
      ++at;
      continue;
    }
    const auto seq = next_utf8_sequence(bytes, at);
    if (!seq.valid) return false;
    at += seq.length;
  }
  return true;
}

std::string valid_utf8(std::string_view bytes) {
  if (is_valid_utf8(bytes)) return std::string(bytes);
  std::string out;
  out.reserve(bytes.size() + 16);
  for (std::size_t at = 0; at < bytes.size();) {
    const auto seq = next_utf8_sequence(bytes, at);
    if (seq.valid)
      out.append(bytes.substr(at, seq.length));
    else
      out += kReplacementCharacter;
    at += seq.length;
  }
  return out;
}

std::string terminal_safe(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size());
  for (std::size_t at = 0; at < bytes.size();) {
    const unsigned char c = static_cast<unsigned char>(bytes[at]);
    if (plain_ascii(c)) {
      out += static_cast<char>(c);
      ++at;
      continue;
    }
    const auto seq = next_utf8_sequence(bytes, at);
    if (!seq.valid)
      out += kReplacementCharacter;
    else if (detail::is_control_character(seq.code_point))
      append_escape(out, seq.code_point);
    else
      out.append(bytes.substr(at, seq.length));
    at += seq.length;
  }
  return out;
}

std::string shortened(std::string_view utf8, std::size_t max_bytes) {
  if (utf8.size() <= max_bytes) return std::string(utf8);
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(utf8[cut]) & 0xC0) == 0x80) --cut;
  return std::string(utf8.substr(0, cut)) + "...";
}

std::string file_name_safe(std::string_view name, std::size_t max_bytes) {
  std::string out;
  for (const char ch : name) {
    if (out.size() >= max_bytes) break;
    const unsigned char c = static_cast<unsigned char>(ch);
    const bool kept = (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                      c == '.' || c == '_' || c == '-' || c == '+';
    if (out.empty() && (c == '.' || c == '-')) continue;
    if (kept)
      out += static_cast<char>(c);
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  return out.empty() ? "unnamed" : out;
}

}  // namespace text
