#include "model/formation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace model {
namespace {

using nlohmann::json;

constexpr double kDefaultHalfLength = 52.5;
constexpr double kDefaultHalfWidth = 34.0;
constexpr int kMaxGridSide = 64;

struct Parser {
  std::string_view source;

  Error fail(std::string_view field, std::string_view what) const {
    std::string message(source);
    message += ": ";
    message += field;
    message += ": ";
    message += what;
    return Error{message};
  }
};

bool read_int(const json& value, int& out) {
  if (!value.is_number_integer()) return false;
  const auto v = value.get<long long>();
  if (v < -1000000 || v > 1000000) return false;
  out = static_cast<int>(v);
  return true;
}

bool read_finite(const json& value, double& out) {
  if (!value.is_number()) return false;
  out = value.get<double>();
  return std::isfinite(out);
}

std::string cell_text(int column, int row) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "[%d, %d]", column, row);
  return buf;
}

// The cell a point of the default pitch falls in (left side's frame).
ZoneCell default_cell(const Vec2& p, int columns, int rows) {
  const auto index = [](double t, int n) {
    if (!(t > 0)) return 0;  // also NaN from a broken show
    if (t >= 1) return n - 1;
    return std::min(static_cast<int>(t * n), n - 1);
  };
  return {index((p.x() + kDefaultHalfLength) / (2 * kDefaultHalfLength), columns),
          index((p.y() + kDefaultHalfWidth) / (2 * kDefaultHalfWidth), rows)};
}

}  // namespace

Result<Formation> parse_formation(std::string_view text, std::string_view source_name) {
  const Parser p{source_name};
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return p.fail("(document)", "not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!doc.is_object()) return p.fail("(document)", "expected a JSON object");

  Formation formation;
  if (!doc.contains("name") || !doc["name"].is_string() || doc["name"].get<std::string>().empty())
    return p.fail("name", "missing or not a non-empty string");
  formation.name = doc["name"].get<std::string>();

  for (const auto& [key, target] : {std::pair{"columns", &formation.columns},
                                    std::pair{"rows", &formation.rows}}) {
    if (!doc.contains(key)) return p.fail(key, "missing");
    if (!read_int(doc[key], *target) || *target < 1 || *target > kMaxGridSide)
      return p.fail(key, "expected an integer in 1.." + std::to_string(kMaxGridSide));
  }

  if (!doc.contains("players") || !doc["players"].is_array())
    return p.fail("players", "missing or not an array");
  const json& players = doc["players"];
  if (players.size() != 11)
    return p.fail("players", "expected 11 players, found " + std::to_string(players.size()));

  std::array<bool, 11> seen{};
  for (std::size_t i = 0; i < players.size(); ++i) {
    const std::string at = "players[" + std::to_string(i) + "]";
    const json& entry = players[i];
    if (!entry.is_object()) return p.fail(at, "expected an object");

    FormationRole role;
    if (!entry.contains("unum") || !read_int(entry["unum"], role.unum) || role.unum < 1 ||
        role.unum > 11)
      return p.fail(at + ".unum", "missing or not an integer in 1..11");
    if (seen[role.unum - 1])
      return p.fail(at + ".unum", "unum " + std::to_string(role.unum) + " appears twice");
    seen[role.unum - 1] = true;

    if (entry.contains("role")) {
      if (!entry["role"].is_string()) return p.fail(at + ".role", "expected a string");
      role.role = entry["role"].get<std::string>();
    }

    if (!entry.contains("zone") || !entry["zone"].is_array() || entry["zone"].size() != 2 ||
        !read_int(entry["zone"][0], role.zone.column) || !read_int(entry["zone"][1], role.zone.row))
      return p.fail(at + ".zone", "expected [column, row] integers");
    if (role.zone.column < 0 || role.zone.column >= formation.columns)
      return p.fail(at + ".zone", "column " + std::to_string(role.zone.column) + " outside 0.." +
                                      std::to_string(formation.columns - 1));
    if (role.zone.row < 0 || role.zone.row >= formation.rows)
      return p.fail(at + ".zone", "row " + std::to_string(role.zone.row) + " outside 0.." +
                                      std::to_string(formation.rows - 1));

    double hx = 0, hy = 0;
    if (!entry.contains("home") || !entry["home"].is_array() || entry["home"].size() != 2 ||
        !read_finite(entry["home"][0], hx) || !read_finite(entry["home"][1], hy))
      return p.fail(at + ".home", "expected [x, y] finite numbers (metres)");
    if (std::abs(hx) > kDefaultHalfLength || std::abs(hy) > kDefaultHalfWidth)
      return p.fail(at + ".home", "outside the 105 x 68 pitch");
    role.home = Vec2(hx, hy);
    const ZoneCell home_cell = default_cell(role.home, formation.columns, formation.rows);
    if (home_cell != role.zone)
      return p.fail(at + ".home", "lies in zone " + cell_text(home_cell.column, home_cell.row) +
                                      ", not in its zone " +
                                      cell_text(role.zone.column, role.zone.row));

    formation.roles[role.unum - 1] = std::move(role);
  }
  return formation;
}

namespace {
// A field point in the left side's frame of the default pitch.
Vec2 to_team_frame(const Vec2& point, Side side, const FieldGeometry& field) {
  const Vec2 scaled(point.x() * kDefaultHalfLength / (field.pitch_length / 2),
                    point.y() * kDefaultHalfWidth / (field.pitch_width / 2));
  return side == Side::Left ? scaled : Vec2(-scaled);
}
}  // namespace

ZoneCell zone_of(const Vec2& point, Side side, const Formation& formation,
                 const FieldGeometry& field) {
  return default_cell(to_team_frame(point, side, field), formation.columns, formation.rows);
}

Vec2 home_position(int unum, Side side, const Formation& formation, const FieldGeometry& field) {
  const Vec2& home = formation.role(unum).home;
  const Vec2 scaled(home.x() * (field.pitch_length / 2) / kDefaultHalfLength,
                    home.y() * (field.pitch_width / 2) / kDefaultHalfWidth);
  return side == Side::Left ? scaled : Vec2(-scaled);
}

int zone_distance(const ZoneCell& a, const ZoneCell& b) {
  return std::max(std::abs(a.column - b.column), std::abs(a.row - b.row));
}

}  // namespace model
