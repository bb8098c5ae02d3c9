#pragma once
// The shots of `fieldlens analyse` as rows: what --json lists, what --csv writes and what
// --from-csv reads back. A row holds every input the calibration needs, and the CSV writes
// doubles with 17 significant digits, so a summary refitted from CSV shards is the summary of
// one run over all the files.
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/calibration.h"
#include "model/shots.h"
#include "model/xg_model.h"

namespace fieldlens::analysis {

struct ShotRow {
  std::string file;
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  double x = 0, y = 0, d = 0, alpha = 0;
  int xi = 0;
  double f = 1, fmax = 1, s = 0;
  std::optional<double> xg;  // none without an xG model
  std::string outcome;       // goal, saved, blocked, missed
  bool goal = false;
  // The rest of the calibration's inputs.
  double goal_line_m = 0, distance_m = 0, goalie_line_m = 0, goalie_shooter_m = 0, open_angle = 0;
  double d_unit = 1;
  // Where the kick is in its log's timeline (the window jumps there); not in the CSV or the
  // JSON: 0 in rows read back from CSV.
  std::size_t show = 0;
};

ShotRow shot_row(const model::Shot& shot, const std::string& file, double d_unit, const model::XgModel* xg);
// `game` numbers the row's file for leave-one-game-out.
model::ShotSample shot_sample(const ShotRow& row, int game);

// Rows sorted by file, then cycle, side and unum (stable: a file's order is kept on a tie).
void sort_rows(std::vector<ShotRow>& rows);

extern const char* const kCsvHeader;  // the first line, without '\n'
void write_csv(std::ostream& out, const std::vector<ShotRow>& rows);  // header + one line per row
// The rows of one CSV file's text; on a bad line nothing is returned and `error` says
// which line and why.
std::optional<std::vector<ShotRow>> parse_csv(std::string_view text, std::string* error);

}  // namespace fieldlens::analysis
