#include "app/analysis/shot_rows.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <ostream>

namespace fieldlens::analysis {

const char* const kCsvHeader =
    "file,cycle,side,unum,x,y,d,alpha,xi,f,fmax,s,xg,outcome,goal,"
    "goal_line_m,distance_m,goalie_line_m,goalie_shooter_m,open_angle,d_unit";

namespace {

constexpr int kColumns = 21;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// One record's fields from `text` at `pos` (advanced past its line end); false on a bad quote.
bool read_record(std::string_view text, std::size_t& pos, std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  bool quoted = false;
  while (pos < text.size()) {
    const char c = text[pos++];
    if (quoted) {
      if (c == '"') {
        if (pos < text.size() && text[pos] == '"') fields.back() += '"', ++pos;
        else quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"' && fields.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return !quoted;
}

template <typename T>
bool parse_number(const std::string& s, T& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}

}  // namespace

ShotRow shot_row(const model::Shot& shot, const std::string& file, double d_unit, const model::XgModel* xg) {
  ShotRow r;
  r.file = file;
  r.cycle = shot.kick.cycle;
  r.side = model::side_char(shot.kick.kicker.side);
  r.unum = shot.kick.kicker.unum;
  r.x = shot.position.x();
  r.y = shot.position.y();
  r.d = shot.eval.d;
  r.alpha = shot.eval.alpha;
  r.xi = shot.eval.interference.xi();
  r.f = shot.eval.kick.f;
  r.fmax = shot.eval.kick.f_max;
  r.s = shot.eval.s;
  r.outcome = std::string(model::outcome_name(shot.outcome));
  r.goal = shot.outcome == model::ShotOutcome::Goal;
  r.goal_line_m = shot.goal_line_m;
  r.distance_m = shot.goal_distance_m;
  r.goalie_line_m = shot.goalie.to_shot_line;
  r.goalie_shooter_m = shot.goalie.to_shooter;
  r.open_angle = shot.goalie.open_angle;
  r.d_unit = d_unit;
  r.show = shot.kick.show_index;
  if (xg) r.xg = model::xg_probability(*xg, shot_sample(r, 0));
  return r;
}

model::ShotSample shot_sample(const ShotRow& r, int game) {
  model::ShotSample s;
  s.game = game;
  s.goal = r.goal;
  s.s = r.s;
  s.goal_line_m = r.goal_line_m;
  s.alpha = r.alpha;
  s.f = r.f;
  s.f_max = r.fmax;
  s.xi = r.xi;
  s.distance_m = r.distance_m;
  s.goalie_line_m = r.goalie_line_m;
  s.goalie_shooter_m = r.goalie_shooter_m;
  s.open_angle = r.open_angle;
  return s;
}

void sort_rows(std::vector<ShotRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const ShotRow& a, const ShotRow& b) {
    if (a.file != b.file) return a.file < b.file;
    if (a.cycle != b.cycle) return a.cycle < b.cycle;
    if (a.side != b.side) return a.side < b.side;
    return a.unum < b.unum;
  });
}

void write_csv(std::ostream& out, const std::vector<ShotRow>& rows) {
  out << kCsvHeader << "\n";
  for (const ShotRow& r : rows) {
    out << csv_field(r.file) << ',' << r.cycle << ',' << r.side << ',' << r.unum;
    for (const double v : {r.x, r.y, r.d, r.alpha}) out << ',' << number(v);
    out << ',' << r.xi;
    for (const double v : {r.f, r.fmax, r.s}) out << ',' << number(v);
    out << ',' << (r.xg ? number(*r.xg) : std::string()) << ',' << r.outcome << ',' << (r.goal ? 1 : 0);
    for (const double v : {r.goal_line_m, r.distance_m, r.goalie_line_m, r.goalie_shooter_m, r.open_angle, r.d_unit})
      out << ',' << number(v);
    out << "\n";
  }
}

std::optional<std::vector<ShotRow>> parse_csv(std::string_view text, std::string* error) {
  const auto fail = [&](std::size_t line, const std::string& why) -> std::optional<std::vector<ShotRow>> {
    if (error) *error = "line " + std::to_string(line) + ": " + why;
    return std::nullopt;
  };
  std::vector<ShotRow> rows;
  std::vector<std::string> f;
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    ++line;
    if (!read_record(text, pos, f)) return fail(line, "a quoted field is not closed");
    if (line == 1) {
      std::string joined;
      for (std::size_t i = 0; i < f.size(); ++i) joined += (i ? "," : "") + f[i];
      if (joined != kCsvHeader) return fail(1, "not the header of `fieldlens analyse --csv`");
      continue;
    }
    if (f.size() == 1 && f[0].empty()) continue;  // a blank line
    if (f.size() != kColumns)
      return fail(line, std::to_string(f.size()) + " fields, expected " + std::to_string(kColumns));
    ShotRow r;
    r.file = f[0];
    bool ok = parse_number(f[1], r.cycle) && f[2].size() == 1 && (f[2][0] == 'l' || f[2][0] == 'r') &&
              parse_number(f[3], r.unum) && parse_number(f[4], r.x) && parse_number(f[5], r.y) &&
              parse_number(f[6], r.d) && parse_number(f[7], r.alpha) && parse_number(f[8], r.xi) &&
              parse_number(f[9], r.f) && parse_number(f[10], r.fmax) && parse_number(f[11], r.s);
    r.side = f[2].empty() ? 'l' : f[2][0];
    if (ok && !f[12].empty()) {
      double xg = 0;
      ok = parse_number(f[12], xg);
      r.xg = xg;
    }
    r.outcome = f[13];
    ok = ok && (r.outcome == "goal" || r.outcome == "saved" || r.outcome == "blocked" || r.outcome == "missed") &&
         (f[14] == "0" || f[14] == "1");
    r.goal = f[14] == "1";
    ok = ok && parse_number(f[15], r.goal_line_m) && parse_number(f[16], r.distance_m) &&
         parse_number(f[17], r.goalie_line_m) && parse_number(f[18], r.goalie_shooter_m) &&
         parse_number(f[19], r.open_angle) && parse_number(f[20], r.d_unit);
    if (!ok) return fail(line, "a field is not what `fieldlens analyse --csv` writes");
    rows.push_back(std::move(r));
  }
  if (line == 0) return fail(1, "empty file, no header");
  return rows;
}

}  // namespace fieldlens::analysis
