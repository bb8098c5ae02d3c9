#pragma once
// One line of a librcsc debug log: `C,S LEVEL TYPE ARGS` (or the older `C LEVEL TYPE ARGS`).
// Messages keep their text byte for byte; shapes get their numbers by name. Coordinates stay in
// the frame they were written in (agent_frame.h turns them to the server's).
#include <cstdint>
#include <string>
#include <string_view>

#include "agentlog/levels.h"

namespace agentlog {

struct LogTime {
  int cycle = 0;
  int stopped = 0;
  auto operator<=>(const LogTime&) const = default;
};

struct Message {
  int stopped = 0;
  LevelMask level = 0;
  std::string text;
};

enum class ShapeKind { Point, Line, Arc, Circle, Triangle, Rect, Sector, Text };
std::string_view shape_kind_name(ShapeKind kind);  // "point", "line", ... "text"

// The numbers a kind uses (the others stay 0): point x y; line x y x2 y2; arc x y r start span;
// circle x y r; triangle x y x2 y2 x3 y3; rect x y (left, top) w h; sector x y r_min r_max
// start span; text x y text. Angles in degrees, clockwise on screen (rcss +y down).
struct Shape {
  ShapeKind kind = ShapeKind::Point;
  bool fill = false;
  int stopped = 0;
  LevelMask level = 0;
  double x = 0, y = 0, x2 = 0, y2 = 0, x3 = 0, y3 = 0;
  double r = 0, r_min = 0, r_max = 0, start = 0, span = 0, w = 0, h = 0;
  std::string text;
  std::string color;  // as written; empty: the default pen
};

// The header only: time, level and the byte where the type letter is. Nothing when the line
// has no valid header (stray text).
struct LineHeader {
  LogTime time;
  LevelMask level = 0;
  std::size_t type_at = 0;
};
bool parse_line_header(std::string_view line, LineHeader& header);

enum class LineKind { Message, Shape, Stray, BadShape, UnknownType };
struct ParsedLine {
  LineKind kind = LineKind::Stray;
  LineHeader header;
  Message message;
  Shape shape;
};
// `line` without its '\n' (a trailing '\r' is dropped here).
ParsedLine parse_log_line(std::string_view line);

}  // namespace agentlog
