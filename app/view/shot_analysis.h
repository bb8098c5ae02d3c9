#pragma once
// The Analysis panel's data, apart from ImGui (issue 16): the shots of the open log (found
// once it has loaded, off the UI thread) or of a folder of logs (File > Analyse folder, on a
// pool of threads as `fieldlens analyse` uses), with their summary. The work is
// app/analysis/log_analysis.h's, so the panel shows what `fieldlens analyse` prints.
#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/analysis/log_analysis.h"
#include "model/calibration.h"
#include "model/xg_model.h"
#include "monitor/timeline.h"

namespace fieldlens::view {

struct AnalysisResult {
  bool folder = false;              // a folder's logs; false: the open log
  std::string source;               // the open log's label, or the folder
  double d_unit = 1;                // S of every row is at this d_unit
  std::vector<analysis::GameRow> games;
  std::vector<analysis::ShotRow> rows;  // sorted as `analyse` sorts them (analysis::sort_rows)
  std::vector<std::string> failures;    // "FILE: why", a line each; the other files are analysed
  model::Calibration summary;
};

struct AnalysisProgress {
  bool running = false;
  std::size_t files_done = 0, files_total = 0, shots = 0;
};

// Owned and called by the UI thread; each analysis runs on threads of its own and is
// published whole when done. A new request stops the one it replaces (a folder's files not
// started yet are left), and the destructor waits for what still runs.
class ShotAnalysis {
 public:
  ShotAnalysis();
  ~ShotAnalysis();
  ShotAnalysis(const ShotAnalysis&) = delete;
  ShotAnalysis& operator=(const ShotAnalysis&) = delete;

  // Once a frame: keeps the open log's analysis in step with `timeline` and `d_unit`, started
  // only when it is not `loading` (a live or loading timeline is not analysed). The rows name
  // `label` as their file. True when there is something new to show.
  bool update(const std::shared_ptr<const monitor::Timeline>& timeline, const std::string& label, double d_unit,
              bool loading);
  // The logs under `folder` (or the one log `folder` names), `jobs` at once (0: one per core).
  void analyse_folder(const std::string& folder, double d_unit, unsigned jobs = 0);
  void forget_folder();

  // What is done (null while none is).
  std::shared_ptr<const AnalysisResult> open_log() const;
  std::shared_ptr<const AnalysisResult> folder() const;
  AnalysisProgress open_log_progress() const;
  AnalysisProgress folder_progress() const;
  bool running() const;
  // Waits until nothing runs or `timeout_ms` passed (tests, the headless render); true when done.
  bool wait(int timeout_ms) const;

  struct Job;

 private:
  void retire(std::unique_ptr<Job>& job);
  void join_finished();

  std::optional<model::XgModel> xg_;
  std::unique_ptr<Job> open_, folder_;
  std::vector<std::unique_ptr<Job>> retired_;  // stopped, joined once they end
  std::shared_ptr<const monitor::Timeline> open_timeline_;  // what open_ analyses
  double open_d_unit_ = 0;
  bool seen_open_ = false, seen_folder_ = false;
  std::size_t seen_files_ = 0;
};

// The result's rows as the summary: one AnalysisResult from the rows of `games` (sorted,
// summarised, failures listed), for the holder and its tests.
AnalysisResult make_result(std::vector<analysis::GameResult> games, bool folder, std::string source, double d_unit,
                           std::vector<std::string> failures = {});

}  // namespace fieldlens::view
