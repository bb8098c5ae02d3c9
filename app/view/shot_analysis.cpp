#include "app/view/shot_analysis.h"

#include <chrono>
#include <exception>

namespace fieldlens::view {

struct ShotAnalysis::Job {
  std::atomic<bool> cancel{false}, done{false};
  std::atomic<std::size_t> files_done{0}, files_total{0}, shots{0};
  std::shared_ptr<const AnalysisResult> result;  // written before `done` turns true
  std::thread thread;

  AnalysisProgress progress() const {
    return {!done.load(), files_done.load(), files_total.load(), shots.load()};
  }
  std::shared_ptr<const AnalysisResult> finished() const {
    return done.load(std::memory_order_acquire) ? result : nullptr;
  }
};

namespace {

model::ModelParams params_with(double d_unit) {
  model::ModelParams params;  // `analyse`'s: the defaults but for d_unit
  params.d_unit = d_unit;
  return params;
}

void analyse_open_log(ShotAnalysis::Job& job, std::shared_ptr<const monitor::Timeline> timeline, std::string label,
                      double d_unit, const model::XgModel* xg) {
  job.files_total = 1;
  std::vector<analysis::GameResult> games;
  try {
    games.push_back(analysis::analyse_timeline(*timeline, label, params_with(d_unit), xg));
  } catch (const std::exception& e) {  // out of memory: said in the panel, the window goes on
    games.assign(1, analysis::GameResult{});
    games.back().game.file = label;
    games.back().error = e.what();
  }
  job.shots = games.back().rows.size();
  job.files_done = 1;
  job.result = std::make_shared<const AnalysisResult>(make_result(std::move(games), false, std::move(label), d_unit));
  job.done.store(true, std::memory_order_release);
}

void analyse_folder_job(ShotAnalysis::Job& job, std::string folder, double d_unit, unsigned jobs,
                        const model::XgModel* xg) {
  std::vector<std::string> failures;
  const std::vector<std::string> files = analysis::list_logs({folder}, failures);
  job.files_total = files.size();
  std::vector<analysis::GameResult> games =
      analysis::analyse_logs(files, params_with(d_unit), xg, jobs, [&job](const analysis::GameResult& r) {
        job.shots += r.rows.size();
        ++job.files_done;
      }, &job.cancel);
  if (files.empty() && failures.empty()) failures.push_back(folder + ": no game logs (.rcg, .rcg.gz) here");
  job.result = std::make_shared<const AnalysisResult>(
      make_result(std::move(games), true, std::move(folder), d_unit, std::move(failures)));
  job.done.store(true, std::memory_order_release);
}

}  // namespace

AnalysisResult make_result(std::vector<analysis::GameResult> games, bool folder, std::string source, double d_unit,
                           std::vector<std::string> failures) {
  AnalysisResult r;
  r.folder = folder;
  r.source = std::move(source);
  r.d_unit = d_unit;
  r.failures = std::move(failures);
  for (analysis::GameResult& g : games) {
    if (!g.error.empty())
      r.failures.push_back(g.game.file + ": " + g.error +
                           (g.analysed ? " (the shows before it were analysed)" : " (skipped)"));
    if (!g.analysed) continue;
    r.games.push_back(g.game);
    r.rows.insert(r.rows.end(), std::make_move_iterator(g.rows.begin()), std::make_move_iterator(g.rows.end()));
  }
  analysis::sort_rows(r.rows);
  r.summary = analysis::summarise(r.rows);
  return r;
}

ShotAnalysis::ShotAnalysis() : xg_(analysis::bundled_xg_model()) {}

ShotAnalysis::~ShotAnalysis() {
  retire(open_);
  retire(folder_);
  for (auto& job : retired_) job->thread.join();
}

void ShotAnalysis::retire(std::unique_ptr<Job>& job) {
  if (!job) return;
  job->cancel = true;
  retired_.push_back(std::move(job));
}

void ShotAnalysis::join_finished() {
  for (auto it = retired_.begin(); it != retired_.end();) {
    if ((*it)->done.load()) {
      (*it)->thread.join();
      it = retired_.erase(it);
    } else {
      ++it;
    }
  }
}

bool ShotAnalysis::update(const std::shared_ptr<const monitor::Timeline>& timeline, const std::string& label,
                          double d_unit, bool loading) {
  join_finished();
  bool news = false;
  if (timeline != open_timeline_ || d_unit != open_d_unit_) {
    if (open_) news = true;  // the old analysis is of another log or model: no longer shown
    retire(open_);
    open_timeline_ = nullptr;
    if (timeline && !loading && !timeline->empty()) {
      open_timeline_ = timeline;
      open_d_unit_ = d_unit;
      open_ = std::make_unique<Job>();
      open_->thread = std::thread(analyse_open_log, std::ref(*open_), timeline, label, d_unit, xg_ ? &*xg_ : nullptr);
      seen_open_ = false;
    }
  }
  if (open_ && !seen_open_ && open_->done.load()) news = seen_open_ = true;
  if (folder_) {
    const AnalysisProgress p = folder_->progress();
    if (p.files_done != seen_files_) news = true, seen_files_ = p.files_done;
    if (!seen_folder_ && !p.running) news = seen_folder_ = true;
  }
  return news;
}

void ShotAnalysis::analyse_folder(const std::string& folder, double d_unit, unsigned jobs) {
  retire(folder_);
  folder_ = std::make_unique<Job>();
  seen_folder_ = false;
  seen_files_ = 0;
  folder_->thread = std::thread(analyse_folder_job, std::ref(*folder_), folder, d_unit, jobs, xg_ ? &*xg_ : nullptr);
}

void ShotAnalysis::forget_folder() { retire(folder_); }

std::shared_ptr<const AnalysisResult> ShotAnalysis::open_log() const { return open_ ? open_->finished() : nullptr; }
std::shared_ptr<const AnalysisResult> ShotAnalysis::folder() const { return folder_ ? folder_->finished() : nullptr; }
AnalysisProgress ShotAnalysis::open_log_progress() const { return open_ ? open_->progress() : AnalysisProgress{}; }
AnalysisProgress ShotAnalysis::folder_progress() const { return folder_ ? folder_->progress() : AnalysisProgress{}; }

bool ShotAnalysis::running() const {
  return open_log_progress().running || folder_progress().running;
}

bool ShotAnalysis::wait(int timeout_ms) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (running()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace fieldlens::view
