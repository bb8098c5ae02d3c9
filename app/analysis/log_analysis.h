#pragma once
// The shots of game logs and their summary, apart from any front end (issue 16): what
// `fieldlens analyse` prints and the window's Analysis panel shows come from these same
// functions, so the two agree shot for shot.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/analysis/shot_rows.h"
#include "model/calibration.h"
#include "model/model_params.h"
#include "model/xg_model.h"
#include "monitor/timeline.h"

namespace fieldlens::analysis {

struct GameRow {
  std::string file;
  std::string left_team, right_team;
  int left_score = 0, right_score = 0;
  bool known_teams = false;  // false for games read back from CSV
  int shots = 0, goals = 0;
};

struct GameResult {
  GameRow game;
  std::vector<ShotRow> rows;
  std::string error;  // the log's fault, "" when it loaded whole
  bool analysed = false;
};

bool is_log_name(const std::string& name);  // *.rcg, *.rcg.gz

// The logs named, folders searched (recursively), sorted and each once; `errors` gets a line
// ("PATH: why") for each input that is neither a file nor a readable folder.
std::vector<std::string> list_logs(const std::vector<std::string>& inputs, std::vector<std::string>& errors);

// The shots of a loaded game, as rows naming `file` (each shot's xg from `xg`, if any).
GameResult analyse_timeline(const monitor::Timeline& timeline, const std::string& file,
                            const model::ModelParams& params, const model::XgModel* xg);
// One log read and analysed; `load_threads` parse it (monitor::load_rcg_file).
GameResult analyse_log(const std::string& path, const model::ModelParams& params, const model::XgModel* xg,
                       unsigned load_threads);

// Called from the pool's threads as each file is done (any order), before the next starts.
using FileDone = std::function<void(const GameResult& result)>;
// `files` on a pool of `jobs` threads (0: one per core, never more than files), each read
// once; a file that throws is a GameResult with its error. Results in the order of `files`.
// `cancel` (may be null), once true, leaves the files not yet started unanalysed.
std::vector<GameResult> analyse_logs(const std::vector<std::string>& files, const model::ModelParams& params,
                                     const model::XgModel* xg, unsigned jobs, const FileDone& done = {},
                                     const std::atomic<bool>* cancel = nullptr);

// The summary of `rows` (sorted with sort_rows; each distinct file is one game).
model::Calibration summarise(const std::vector<ShotRow>& rows);

// The bundled xG model (assets/xg/default.json), if this build has one.
std::optional<model::XgModel> bundled_xg_model();

}  // namespace fieldlens::analysis
