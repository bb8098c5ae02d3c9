#pragma once
// Formations (section 6.1, figures 8 and 9): a zone grid over the pitch and each player's
// main zone and home position, written for the LEFT side attacking +x. The right side uses
// the same data turned by 180 degrees (x -> -x, y -> -y), as its agents see the field.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>

#include "model/field_geometry.h"
#include "model/result.h"
#include "model/side.h"
#include "model/vec2.h"

namespace model {

struct ZoneCell {
  int column = 0;  // 0 at the team's own goal line
  int row = 0;     // 0 at y = -pitch_width/2 in the left side's frame
  bool operator==(const ZoneCell&) const = default;
};

struct FormationRole {
  int unum = 0;
  std::string role;  // "goalie", "defender", ... (free text, for display)
  ZoneCell zone;     // the main (defensive) area
  Vec2 home = Vec2::Zero();  // metres, left side's frame, on the default 105 x 68 pitch
};

struct Formation {
  std::string name;
  int columns = 1;
  int rows = 1;
  std::array<FormationRole, 11> roles;  // [unum - 1]

  // Out-of-range unums read the nearest slot rather than past the array.
  const FormationRole& role(int unum) const { return roles[std::clamp(unum, 1, 11) - 1]; }
};

// Parses a formation JSON text:
//   {"name": "4-4-2", "columns": 5, "rows": 5,
//    "players": [{"unum": 1, "role": "goalie", "zone": [0, 2], "home": [-49, 0]}, ...]}
// Exactly 11 players, unums 1..11 once each, zones inside the grid, homes inside the pitch
// and inside their own zone. Errors name `source_name` and the field, e.g.
// "442.json: players[3].zone: column 7 outside 0..4".
Result<Formation> parse_formation(std::string_view text, std::string_view source_name);

// The zone grid cell of a field point for `side` (the grid spans the field's pitch; points
// off it fall in the nearest edge cell).
ZoneCell zone_of(const Vec2& point, Side side, const Formation& formation,
                 const FieldGeometry& field);

// The home position of `unum` on the field for `side`, scaled to the field's pitch.
Vec2 home_position(int unum, Side side, const Formation& formation, const FieldGeometry& field);

// 8-connected (Chebyshev) distance of two cells: 0 = the main area, 1 = an assistant area.
int zone_distance(const ZoneCell& a, const ZoneCell& b);

}  // namespace model
