// `fieldlens analyse`: the options, the progress bar and the output (JSON / CSV / text) around
// app/analysis/log_analysis.h, which the window's Analysis panel shares.
#include "app/cli/analyse_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {

using text::terminal_safe;

namespace {

// The logs named, folders searched; each input that is neither printed as an error.
std::vector<std::string> list_logs(const std::vector<std::string>& inputs, std::ostream& err, bool& failed) {
  std::vector<std::string> errors;
  std::vector<std::string> files = analysis::list_logs(inputs, errors);
  for (const std::string& e : errors) print(err, "fieldlens analyse: %s\n", terminal_safe(e).c_str());
  failed = failed || !errors.empty();
  return files;
}

bool parse_shard(const std::string& text, unsigned& k, unsigned& n) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    const unsigned long kk = std::stoul(text.substr(0, slash), &a), nn = std::stoul(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1 || nn == 0 || kk >= nn || nn > 1000000) return false;
    k = static_cast<unsigned>(kk), n = static_cast<unsigned>(nn);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

using analysis::GameResult;

class ProgressBar {
 public:
  ProgressBar(std::ostream& err, bool on, std::size_t total) : err_(err), on_(on), total_(total) {}
  void done_one(std::size_t shots) {
    std::lock_guard lock(mutex_);
    ++files_, shots_ += shots;
    if (!on_) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int width = 30, filled = static_cast<int>(width * files_ / std::max<std::size_t>(total_, 1));
    print(err_, "\r[%s%s] %zu/%zu files, %zu shots, %.1f files/s", std::string(filled, '#').c_str(),
          std::string(width - filled, ' ').c_str(), files_, total_, shots_, files_ / std::max(s, 1e-9));
  }
  void say(const std::string& line) {  // a line of its own, above the bar
    std::lock_guard lock(mutex_);
    if (on_) print(err_, "\r\033[K");
    print(err_, "%s\n", line.c_str());
  }
  void finish() {
    if (on_ && files_ > 0) print(err_, "\n");
  }

 private:
  std::ostream& err_;
  bool on_;
  std::size_t total_, files_ = 0, shots_ = 0;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::vector<GameResult> analyse_logs(const std::vector<std::string>& files, const AnalyseOptions& o,
                                     const model::XgModel* xg, std::ostream& err) {
  model::ModelParams params;
  params.d_unit = o.d_unit;
  ProgressBar bar(err, o.progress, files.size());
  std::vector<GameResult> results = analysis::analyse_logs(files, params, xg, o.jobs, [&](const GameResult& r) {
    if (!r.error.empty())
      bar.say("fieldlens analyse: " + terminal_safe(r.game.file) + ": " + terminal_safe(r.error) +
              (r.analysed ? " (the shows before it were analysed)" : " (skipped)"));
    bar.done_one(r.rows.size());
  });
  bar.finish();
  return results;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

bool read_whole(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return !in.bad();
}

void print_text(std::ostream& out, const std::vector<GameRow>& games, const model::Calibration& c, double d_unit) {
  for (const GameRow& g : games) {
    if (g.known_teams)
      print(out, "%s: %s %d - %d %s, %d shots, %d goals\n", terminal_safe(g.file).c_str(),
            terminal_safe(g.left_team).c_str(), g.left_score, g.right_score, terminal_safe(g.right_team).c_str(),
            g.shots, g.goals);
    else
      print(out, "%s: %d shots, %d goals\n", terminal_safe(g.file).c_str(), g.shots, g.goals);
  }
  print(out, "shots %d, goals %d (d_unit %g m)\n", c.shots, c.goals, d_unit);
  print(out, "S:           AUC %.3f, Brier %.4f, log loss %.4f\n", c.auc, c.brier, c.log_loss);
  print(out, "fitted:      d_unit %.3f m%s (log loss %.4f); threshold S >= %.4g (TPR-FPR %.3f)\n", c.fit.d_unit,
        c.fit.d_unit >= 999 ? " (the search's upper bound: S fits best with d all but ignored)" : "", c.fit.log_loss,
        c.threshold.threshold, c.threshold.tpr_minus_fpr);
  print(out, "leave-one-game-out:\n");
  for (const auto& [name, s] : c.baselines) print(out, "  %-15s AUC %.3f, log loss %.4f\n", name.c_str(), s.auc, s.log_loss);
  print(out, "reliability (S bin: n, mean S, goal rate):\n");
  for (const model::ReliabilityBin& b : c.reliability)
    if (b.n) print(out, "  [%.0e, %.0e): %d, %.4f, %.3f\n", b.lo, b.hi, b.n, b.mean_s, b.goal_rate);
}

}  // namespace

nlohmann::json summary_json(const model::Calibration& c) {
  nlohmann::json j;
  j["shots"] = c.shots;
  j["goals"] = c.goals;
  j["auc"] = number_or_null(c.auc);
  j["brier"] = number_or_null(c.brier);
  j["log_loss"] = number_or_null(c.log_loss);
  j["reliability"] = nlohmann::json::array();
  for (const model::ReliabilityBin& b : c.reliability)
    j["reliability"].push_back({{"lo", b.lo}, {"hi", b.hi}, {"n", b.n}, {"mean_s", b.mean_s}, {"goal_rate", b.goal_rate}});
  j["fit"] = {{"d_unit", number_or_null(c.fit.d_unit)}, {"log_loss", number_or_null(c.fit.log_loss)},
              {"threshold", number_or_null(c.threshold.threshold)}};
  j["baselines"] = nlohmann::json::object();
  for (const auto& [name, s] : c.baselines)
    j["baselines"][name] = {{"auc", number_or_null(s.auc)}, {"log_loss", number_or_null(s.log_loss)}};
  return j;
}

nlohmann::json analyse_json(const std::vector<GameRow>& games, const std::vector<ShotRow>& rows,
                            const model::Calibration& summary, double d_unit) {
  nlohmann::json j;
  j["games"] = nlohmann::json::array();
  for (const GameRow& g : games) {
    nlohmann::json o = {{"file", g.file}, {"shots", g.shots}, {"goals", g.goals}};
    o["teams"] = g.known_teams ? nlohmann::json{{"left", g.left_team}, {"right", g.right_team}} : nlohmann::json(nullptr);
    o["score"] = g.known_teams ? nlohmann::json{{"left", g.left_score}, {"right", g.right_score}} : nlohmann::json(nullptr);
    j["games"].push_back(std::move(o));
  }
  j["shots"] = nlohmann::json::array();
  for (const ShotRow& r : rows)
    j["shots"].push_back({{"file", r.file}, {"cycle", r.cycle}, {"side", std::string(1, r.side)}, {"unum", r.unum},
                          {"x", r.x}, {"y", r.y}, {"d", r.d}, {"alpha", r.alpha}, {"xi", r.xi}, {"f", r.f},
                          {"fmax", r.fmax}, {"s", r.s}, {"xg", r.xg ? nlohmann::json(*r.xg) : nlohmann::json(nullptr)},
                          {"outcome", r.outcome}, {"goal", r.goal}});
  j["summary"] = summary_json(summary);
  j["d_unit"] = d_unit;
  return j;
}

namespace {

// --xg-model's file, else the bundled model; an exit code when the file is not one.
std::optional<int> load_xg(const AnalyseOptions& o, std::optional<model::XgModel>& xg, std::ostream& err) {
  if (o.xg_model.empty()) {
    xg = bundled_xg_model();
    return std::nullopt;
  }
  std::string text, why;
  if (!read_whole(o.xg_model, text)) {
    print(err, "fieldlens analyse: --xg-model %s: cannot read it\n", terminal_safe(o.xg_model).c_str());
    return kExitFailure;
  }
  xg = model::parse_xg_model(text, &why);
  if (!xg) {
    print(err, "fieldlens analyse: --xg-model %s: %s\n", terminal_safe(o.xg_model).c_str(), terminal_safe(why).c_str());
    return kExitFailure;
  }
  return std::nullopt;
}

// --from-csv: the shards' rows, one game per file named in them.
void rows_from_csv(const AnalyseOptions& o, std::vector<GameRow>& games, std::vector<ShotRow>& rows,
                   std::ostream& err, bool& failed) {
  for (const std::string& path : o.from_csv) {
    std::string text, why;
    if (!read_whole(path, text)) {
      print(err, "fieldlens analyse: %s: cannot read it\n", terminal_safe(path).c_str());
      failed = true;
      continue;
    }
    const auto part = parse_csv(text, &why);
    if (!part) {
      print(err, "fieldlens analyse: %s: %s\n", terminal_safe(path).c_str(), terminal_safe(why).c_str());
      failed = true;
      continue;
    }
    rows.insert(rows.end(), part->begin(), part->end());
  }
  sort_rows(rows);
  for (const ShotRow& r : rows) {
    if (games.empty() || games.back().file != r.file) {
      games.emplace_back();
      games.back().file = r.file;
    }
    ++games.back().shots;
    games.back().goals += r.goal ? 1 : 0;
  }
}

// The logs (this shard's), analysed on the pool; an exit code for a bad --shard.
std::optional<int> rows_from_logs(const AnalyseOptions& o, const model::XgModel* xg, std::vector<GameRow>& games,
                                  std::vector<ShotRow>& rows, std::ostream& err, bool& failed) {
  std::vector<std::string> files = list_logs(o.inputs, err, failed);
  if (!o.shard.empty()) {
    unsigned k = 0, n = 1;
    if (!parse_shard(o.shard, k, n)) {
      print(err, "fieldlens analyse: --shard: expected K/N with 0 <= K < N, not '%s'\n", terminal_safe(o.shard).c_str());
      return kExitBadUsage;
    }
    std::vector<std::string> mine;
    for (std::size_t i = k; i < files.size(); i += n) mine.push_back(files[i]);
    files = std::move(mine);
  }
  for (GameResult& g : analyse_logs(files, o, xg, err)) {
    failed |= !g.error.empty();
    if (!g.analysed) continue;
    games.push_back(g.game);
    rows.insert(rows.end(), g.rows.begin(), g.rows.end());
  }
  sort_rows(rows);
  return std::nullopt;
}

// --csv and --save-model; false when one cannot be written.
bool write_files(const AnalyseOptions& o, const std::vector<ShotRow>& rows, std::ostream& err) {
  bool ok = true;
  if (!o.csv_path.empty()) {
    std::ofstream csv(o.csv_path, std::ios::binary);
    write_csv(csv, rows);
    csv.close();
    if (!csv) {
      print(err, "fieldlens analyse: --csv %s: cannot write it\n", terminal_safe(o.csv_path).c_str());
      ok = false;
    }
  }
  if (!o.save_model.empty()) {
    std::vector<model::ShotSample> samples;
    for (const ShotRow& r : rows) samples.push_back(shot_sample(r, 0));
    std::ofstream f(o.save_model, std::ios::binary);
    f << model::xg_model_json(model::fit_xg_model(samples));
    f.close();
    if (!f) {
      print(err, "fieldlens analyse: --save-model %s: cannot write it\n", terminal_safe(o.save_model).c_str());
      ok = false;
    }
  }
  return ok;
}

}  // namespace

int run_analyse(const AnalyseOptions& o, std::ostream& out, std::ostream& err) {
  if (!(o.d_unit > 0) || !std::isfinite(o.d_unit)) {
    print(err, "fieldlens analyse: --d-unit: expected a positive number of metres\n");
    return kExitBadUsage;
  }
  if (o.inputs.empty() == o.from_csv.empty()) {
    print(err, "fieldlens analyse: give logs or folders, or --from-csv FILES (not both)\n");
    return kExitBadUsage;
  }
  std::optional<model::XgModel> xg;
  if (const auto code = load_xg(o, xg, err)) return *code;
  bool failed = false;
  std::vector<GameRow> games;
  std::vector<ShotRow> rows;
  if (!o.from_csv.empty()) {
    rows_from_csv(o, games, rows, err, failed);
  } else if (const auto code = rows_from_logs(o, xg ? &*xg : nullptr, games, rows, err, failed)) {
    return *code;
  }
  const model::Calibration summary = summarise(rows);
  failed |= !write_files(o, rows, err);
  if (o.json) {
    out << text::json_dump(analyse_json(games, rows, summary, o.d_unit), 2) << "\n";
  } else {
    print_text(out, games, summary, o.d_unit);
  }
  out.flush();
  return failed ? kExitFailure : kExitOk;
}

void add_analyse_command(CLI::App& root, CommandRunner& run) {
  auto o = std::make_shared<AnalyseOptions>();
  CLI::App* cmd = root.add_subcommand(
      "analyse", "Shots of game logs: S against real goals, the fitted d_unit and logistic xG baselines");
  cmd->add_option("logs", o->inputs, "Game logs (.rcg / .rcg.gz) or folders holding them");
  cmd->add_option("--from-csv", o->from_csv, "Summarise the CSVs of earlier runs (shards) instead of logs");
  cmd->add_flag("--json", o->json, "Print games, shots and the summary as one JSON object");
  cmd->add_option("--csv", o->csv_path, "Write the shots to this CSV file (with a header)");
  cmd->add_option("--d-unit", o->d_unit, "Metres per unit of d (default 1)");
  cmd->add_option("--jobs", o->jobs, "Logs analysed at once (default: one per core)");
  cmd->add_option("--shard", o->shard, "K/N: only files K, K+N, K+2N, ... of the sorted list (K from 0)");
  cmd->add_option("--save-model", o->save_model, "Fit the xG model on these shots and save it (JSON)");
  cmd->add_option("--xg-model", o->xg_model, "The xG model for each shot's xg (default: the bundled one)");
  cmd->callback([&run, o] {
    run = [o] {
      o->progress = ::isatty(STDERR_FILENO) != 0;
      return run_analyse(*o, std::cout, std::cerr);
    };
  });
}

}  // namespace fieldlens::cli
