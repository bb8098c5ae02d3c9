#include "agentlog/log_line.h"

#include <charconv>
#include <cmath>

namespace agentlog {

std::string_view shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Point: return "point";
    case ShapeKind::Line: return "line";
    case ShapeKind::Arc: return "arc";
    case ShapeKind::Circle: return "circle";
    case ShapeKind::Triangle: return "triangle";
    case ShapeKind::Rect: return "rect";
    case ShapeKind::Sector: return "sector";
    case ShapeKind::Text: return "text";
  }
  return "point";
}

namespace {

bool read_int(std::string_view s, std::size_t& at, long long& value) {
  const char* begin = s.data() + at;
  const auto [p, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || p == begin) return false;
  at = static_cast<std::size_t>(p - s.data());
  return true;
}

// A finite number after one or more spaces.
bool read_number(std::string_view s, std::size_t& at, double& value) {
  std::size_t i = at;
  while (i < s.size() && s[i] == ' ') ++i;
  if (i == at || i >= s.size()) return false;
  const char* begin = s.data() + i;
  const auto [p, ec] = std::from_chars(begin, s.data() + s.size(), value);
  if (ec != std::errc() || p == begin || !std::isfinite(value)) return false;
  at = static_cast<std::size_t>(p - s.data());
  return true;
}

// The colour after the numbers: the writer puts one space before a name form; none for #rrggbb
// right after a number is impossible, so one leading space is dropped and the rest kept.
std::string rest_as_color(std::string_view s, std::size_t at) {
  std::string_view rest = s.substr(at);
  if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  while (!rest.empty() && rest.back() == ' ') rest.remove_suffix(1);
  return std::string(rest);
}

}  // namespace

bool parse_line_header(std::string_view line, LineHeader& header) {
  std::size_t at = 0;
  long long cycle = 0, stopped = 0, level = 0;
  if (line.empty() || line[0] < '0' || line[0] > '9') return false;
  if (!read_int(line, at, cycle) || cycle > 0x7fffffff) return false;
  if (at < line.size() && line[at] == ',') {
    ++at;
    if (at >= line.size() || line[at] < '0' || line[at] > '9') return false;
    if (!read_int(line, at, stopped) || stopped > 0x7fffffff) return false;
  }
  if (at >= line.size() || line[at] != ' ') return false;
  ++at;
  if (!read_int(line, at, level) || level < -2147483648LL || level > 0xffffffffLL) return false;
  if (at + 1 >= line.size() || line[at] != ' ') return false;
  ++at;
  if (at + 1 < line.size() && line[at + 1] != ' ') return false;  // the type is one letter
  header.time = {static_cast<int>(cycle), static_cast<int>(stopped)};
  header.level = static_cast<LevelMask>(static_cast<std::uint64_t>(level) & 0xffffffffu);
  header.type_at = at;
  return true;
}

ParsedLine parse_log_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ParsedLine out;
  if (!parse_line_header(line, out.header)) return out;
  const char type = line[out.header.type_at];
  std::size_t at = out.header.type_at + 1;
  if (type == 'M') {
    out.kind = LineKind::Message;
    out.message.stopped = out.header.time.stopped;
    out.message.level = out.header.level;
    if (at < line.size()) out.message.text.assign(line.substr(at + 1));
    return out;
  }
  Shape& s = out.shape;
  s.stopped = out.header.time.stopped;
  s.level = out.header.level;
  bool ok = false;
  auto num = [&](double& v) { return read_number(line, at, v); };
  switch (type) {
    case 'p': s.kind = ShapeKind::Point; ok = num(s.x) && num(s.y); break;
    case 'l': s.kind = ShapeKind::Line; ok = num(s.x) && num(s.y) && num(s.x2) && num(s.y2); break;
    case 'a':
      s.kind = ShapeKind::Arc;
      ok = num(s.x) && num(s.y) && num(s.r) && num(s.start) && num(s.span);
      break;
    case 'c': case 'C':
      s.kind = ShapeKind::Circle; s.fill = type == 'C'; ok = num(s.x) && num(s.y) && num(s.r);
      break;
    case 't': case 'T':
      s.kind = ShapeKind::Triangle; s.fill = type == 'T';
      ok = num(s.x) && num(s.y) && num(s.x2) && num(s.y2) && num(s.x3) && num(s.y3);
      break;
    case 'r': case 'R':
      s.kind = ShapeKind::Rect; s.fill = type == 'R'; ok = num(s.x) && num(s.y) && num(s.w) && num(s.h);
      break;
    case 's': case 'S':
      s.kind = ShapeKind::Sector; s.fill = type == 'S';
      ok = num(s.x) && num(s.y) && num(s.r_min) && num(s.r_max) && num(s.start) && num(s.span);
      break;
    case 'm': {
      s.kind = ShapeKind::Text;
      ok = num(s.x) && num(s.y);
      if (!ok) break;
      std::string_view rest = line.substr(at);
      if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      if (rest.starts_with("(c ")) {
        const auto close = rest.find(')');
        if (close != std::string_view::npos) {
          s.color.assign(rest.substr(3, close - 3));
          rest.remove_prefix(close + 1);
          if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
        }
      }
      s.text.assign(rest);
      out.kind = LineKind::Shape;
      return out;
    }
    default:
      out.kind = LineKind::UnknownType;
      return out;
  }
  if (!ok) {
    out.kind = LineKind::BadShape;
    return out;
  }
  s.color = rest_as_color(line, at);
  out.kind = LineKind::Shape;
  return out;
}

}  // namespace agentlog
