#pragma once
// `fieldlens analyse LOG... | DIR`: the shots of any number of game logs, S calibrated
// against their goals and compared with logistic xG baselines (issue 16); `--from-csv`
// refits and summarises the CSVs of many shards.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/analysis/log_analysis.h"
#include "model/calibration.h"
#include "model/xg_model.h"

namespace fieldlens::cli {

struct AnalyseOptions {
  std::vector<std::string> inputs;    // logs and folders (searched for *.rcg, *.rcg.gz)
  std::vector<std::string> from_csv;  // instead of logs: the CSVs of earlier runs
  bool json = false;
  std::string csv_path;               // write the shots here
  double d_unit = 1.0;
  unsigned jobs = 0;                  // 0: one per core
  std::string shard;                  // "K/N": files K, K+N, K+2N, ... of the sorted list (K from 0)
  std::string save_model;             // write the xG model fitted on these shots
  std::string xg_model;               // the model for each shot's xg; "": the bundled one
  bool progress = false;              // a progress bar on `err` (the CLI: when stderr is a tty)
};

// The pieces the window shares (app/analysis/log_analysis.h).
using analysis::GameRow;
using analysis::ShotRow;
using analysis::bundled_xg_model;
using analysis::summarise;
using analysis::kCsvHeader;
using analysis::parse_csv;
using analysis::shot_row;
using analysis::sort_rows;
using analysis::write_csv;

nlohmann::json summary_json(const model::Calibration& c);
nlohmann::json analyse_json(const std::vector<GameRow>& games, const std::vector<ShotRow>& rows,
                            const model::Calibration& summary, double d_unit);

// Output on `out`, progress and per-log faults on `err`; the exit code (commands.h): 1 when
// any log or CSV failed (the others are still analysed and reported).
int run_analyse(const AnalyseOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
