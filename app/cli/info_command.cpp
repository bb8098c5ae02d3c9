// `fieldlens info LOG [--json]`: what a game log holds, and how long it took to load.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/commands.h"
#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::cli {
namespace {

struct InfoOptions {
  std::string log_path;
  bool json = false;
};

nlohmann::json to_json(const monitor::LogSummary& s, const monitor::LoadResult& r) {
  nlohmann::json j;
  j["log_version"] = r.log_version;
  j["teams"] = {{"left", s.left_team}, {"right", s.right_team}};
  j["score"] = {{"left", s.left_score}, {"right", s.right_score}};
  if (s.left_penalties || s.right_penalties) {
    j["penalty_score"] = {{"left", s.left_penalties ? s.left_penalties->scored : 0},
                          {"right", s.right_penalties ? s.right_penalties->scored : 0}};
  } else {
    j["penalty_score"] = nullptr;
  }
  j["shows"] = s.shows;
  j["first_cycle"] = s.first_cycle;
  j["last_cycle"] = s.last_cycle;
  j["playmodes"] = nlohmann::json::object();
  for (const auto& [name, count] : s.play_modes) j["playmodes"][name] = count;
  j["goals"] = {{"left", s.left_goals}, {"right", s.right_goals}};
  j["load_seconds"] = r.seconds;
  if (r.error) {
    j["error"] = {{"byte_offset", r.error->byte_offset}, {"line", r.error->line},
                  {"message", r.error->message}};
  }
  return j;
}

void print_text(const monitor::LogSummary& s, const monitor::LoadResult& r, const std::string& path) {
  std::printf("log:        %s (ULG%d%s)\n", path.c_str(), r.log_version, r.gzip ? ", gzip" : "");
  std::printf("teams:      %s vs %s\n", s.left_team.empty() ? "(none)" : s.left_team.c_str(),
              s.right_team.empty() ? "(none)" : s.right_team.c_str());
  std::printf("score:      %d - %d", s.left_score, s.right_score);
  if (s.left_penalties || s.right_penalties)
    std::printf("  (penalties %d - %d)", s.left_penalties ? s.left_penalties->scored : 0,
                s.right_penalties ? s.right_penalties->scored : 0);
  std::printf("\nshows:      %zu (cycles %d..%d)\n", s.shows, s.first_cycle, s.last_cycle);
  std::printf("goals:      left %d, right %d\n", s.left_goals, s.right_goals);
  std::printf("play modes:");
  const char* sep = " ";
  for (const auto& [name, count] : s.play_modes) {
    std::printf("%s%s %d", sep, name.c_str(), count);
    sep = ", ";
  }
  const double s_or_tiny = std::max(r.seconds, 1e-9);
  std::printf("\nloaded in:  %.3f s (%.1f MB of text, %.0f MB/s, %.0f shows/s; timeline %.1f MB)\n",
              r.seconds, r.text_bytes / 1e6, r.text_bytes / 1e6 / s_or_tiny, s.shows / s_or_tiny,
              r.timeline->memory_bytes() / 1e6);
}

int run_info(const InfoOptions& o) {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  int last_percent = -1;
  monitor::Progress progress;
  if (tty) {
    progress = [&](std::uint64_t done, std::uint64_t total) {
      if (total < (4u << 20)) return;  // small logs load in a blink
      const int percent = static_cast<int>(100 * done / (total ? total : 1));
      if (percent == last_percent) return;
      last_percent = percent;
      std::fprintf(stderr, "\rloading %s: %3d%%", o.log_path.c_str(), percent);
    };
  }
  const monitor::LoadResult r = monitor::load_rcg_file(o.log_path, progress);
  if (last_percent >= 0) std::fprintf(stderr, "\r\033[K");
  if (r.error && r.error->line == 0 && r.timeline->empty() && r.log_version == 0) {
    std::fprintf(stderr, "fieldlens info: %s\n", r.error->message.c_str());
    return kExitFailure;
  }
  // A fault part-way: report what loaded before it, then the fault, and fail.
  const monitor::LogSummary s = monitor::summarize(*r.timeline);
  if (o.json) {
    std::cout << to_json(s, r).dump(2) << "\n";
  } else {
    print_text(s, r, o.log_path);
  }
  if (r.error) {
    std::fprintf(stderr, "fieldlens info: %s: %s (what loaded before it is shown above)\n",
                 o.log_path.c_str(), r.error->message.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = root.add_subcommand(
      "info", "Summarise a game log (.rcg / .rcg.gz): teams, score, shows, play modes, goals");
  cmd->add_option("log", options->log_path, "Game log, text ULG4/5/6, plain or gzip")->required();
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->callback([&run, options] { run = [options] { return run_info(*options); }; });
}

}  // namespace fieldlens::cli
