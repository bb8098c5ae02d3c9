#include "app/analysis/log_analysis.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <thread>

#include "app/embed/embedded_files.h"
#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "monitor/shot_reading.h"

namespace fieldlens::analysis {

bool is_log_name(const std::string& name) {
  return name.ends_with(".rcg") || name.ends_with(".rcg.gz");
}

std::vector<std::string> list_logs(const std::vector<std::string>& inputs, std::vector<std::string>& errors) {
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      for (auto it = std::filesystem::recursive_directory_iterator(in, ec);
           !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file(ec) && is_log_name(it->path().filename().string())) files.push_back(it->path().string());
      if (ec) errors.push_back(in + ": " + ec.message());
    } else if (std::filesystem::exists(in, ec)) {
      files.push_back(in);
    } else {
      errors.push_back(in + ": no such file or folder");
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

GameResult analyse_timeline(const monitor::Timeline& timeline, const std::string& file,
                            const model::ModelParams& params, const model::XgModel* xg) {
  GameResult r;
  r.game.file = file;
  if (timeline.empty()) return r;
  r.analysed = true;
  const monitor::LogSummary summary = monitor::summarize(timeline);
  r.game.left_team = summary.left_team, r.game.right_team = summary.right_team;
  r.game.left_score = summary.left_score, r.game.right_score = summary.right_score;
  r.game.known_teams = true;
  for (const model::Shot& s : monitor::read_shots(timeline, params).shots) {
    r.rows.push_back(shot_row(s, file, params.d_unit, xg));
    ++r.game.shots;
    r.game.goals += r.rows.back().goal ? 1 : 0;
  }
  return r;
}

GameResult analyse_log(const std::string& path, const model::ModelParams& params, const model::XgModel* xg,
                       unsigned load_threads) {
  const monitor::LoadResult loaded = monitor::load_rcg_file(path, {}, load_threads);
  GameResult r = analyse_timeline(*loaded.timeline, path, params, xg);
  if (loaded.error) r.error = loaded.error->message;
  return r;
}

std::vector<GameResult> analyse_logs(const std::vector<std::string>& files, const model::ModelParams& params,
                                     const model::XgModel* xg, unsigned jobs, const FileDone& done,
                                     const std::atomic<bool>* cancel) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  jobs = std::clamp<unsigned>(jobs ? jobs : cores, 1, std::max<std::size_t>(files.size(), 1));
  // Files in parallel first; a lone file (or fewer files than cores) parses on the rest.
  const unsigned load_threads = std::max(1u, cores / jobs);
  std::vector<GameResult> results(files.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < files.size();) {
      results[i].game.file = files[i];
      if (cancel && cancel->load()) continue;
      try {
        results[i] = analyse_log(files[i], params, xg, load_threads);
      } catch (const std::exception& e) {
        results[i] = GameResult{};
        results[i].game.file = files[i];
        results[i].error = e.what();
      }
      if (done) done(results[i]);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < jobs; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return results;
}

model::Calibration summarise(const std::vector<ShotRow>& rows) {
  std::map<std::string, int> game_ids;
  for (const ShotRow& r : rows) game_ids.emplace(r.file, 0);
  int id = 0;
  for (auto& [file, n] : game_ids) n = id++;
  std::vector<model::ShotSample> samples;
  samples.reserve(rows.size());
  for (const ShotRow& r : rows) samples.push_back(shot_sample(r, game_ids[r.file]));
  return model::calibrate(samples);
}

std::optional<model::XgModel> bundled_xg_model() {
  const auto text = embedded::find(embedded::xg_models(), "default.json");
  if (!text) return std::nullopt;
  return model::parse_xg_model(*text);
}

}  // namespace fieldlens::analysis
