// `fieldlens info LOG [--json]`: what a game log holds, and how long it took to load.
#include "app/cli/info_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {

using text::terminal_safe;

nlohmann::json info_json(const monitor::LogSummary& s, const monitor::LoadResult& r) {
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

void print_info_text(std::ostream& out, const monitor::LogSummary& s, const monitor::LoadResult& r,
                     const std::string& path, bool shows_decoded) {
  print(out, "log:        %s (ULG%d%s)\n", terminal_safe(path).c_str(), r.log_version, r.gzip ? ", gzip" : "");
  print(out, "teams:      %s vs %s\n", s.left_team.empty() ? "(none)" : terminal_safe(s.left_team).c_str(),
        s.right_team.empty() ? "(none)" : terminal_safe(s.right_team).c_str());
  print(out, "score:      %d - %d", s.left_score, s.right_score);
  if (s.left_penalties || s.right_penalties)
    print(out, "  (penalties %d - %d)", s.left_penalties ? s.left_penalties->scored : 0,
          s.right_penalties ? s.right_penalties->scored : 0);
  print(out, "\nshows:      %zu (cycles %d..%d)\n", s.shows, s.first_cycle, s.last_cycle);
  print(out, "goals:      left %d, right %d\n", s.left_goals, s.right_goals);
  print(out, "play modes:");
  const char* sep = " ";
  for (const auto& [name, count] : s.play_modes) {
    print(out, "%s%s %d", sep, name.c_str(), count);
    sep = ", ";
  }
  const double s_or_tiny = std::max(r.seconds, 1e-9);
  print(out, "\nloaded in:  %.3f s (%.1f MB of text, %.0f MB/s, %.0f shows/s; ", r.seconds, r.text_bytes / 1e6,
        r.text_bytes / 1e6 / s_or_tiny, s.shows / s_or_tiny);
  if (shows_decoded) {
    print(out, "timeline %.1f MB)\n", r.timeline->memory_bytes() / 1e6);
  } else {
    print(out, "shows counted, not decoded: --full decodes them)\n");
  }
}

int run_info(const InfoOptions& o, std::ostream& out, std::ostream& err) {
  int last_percent = -1;
  monitor::Progress progress;
  if (o.progress) {
    progress = [&](std::uint64_t done, std::uint64_t total) {
      if (total < (4u << 20)) return;  // small logs load in a blink
      const int percent = static_cast<int>(100 * done / (total ? total : 1));
      if (percent == last_percent) return;
      last_percent = percent;
      print(err, "\rloading %s: %3d%%", terminal_safe(o.log_path).c_str(), percent);
    };
  }
  monitor::ShowCycles cycles;
  const monitor::LoadResult r =
      o.full ? monitor::load_rcg_file(o.log_path, progress) : monitor::scan_rcg_file(o.log_path, cycles, progress);
  if (o.full) cycles = monitor::show_cycles(*r.timeline);
  if (last_percent >= 0) print(err, "\r\033[K");
  if (r.error && r.error->line == 0 && r.timeline->empty() && r.log_version == 0) {
    print(err, "fieldlens info: %s\n", terminal_safe(r.error->message).c_str());
    return kExitFailure;
  }
  // A fault part-way: report what loaded before it, then the fault, and fail.
  const monitor::LogSummary s = monitor::summarize(*r.timeline, cycles);
  std::ostringstream buffer;  // written in one go, not a write() per field
  if (o.json) {
    buffer << text::json_dump(info_json(s, r), 2) << "\n";
  } else {
    print_info_text(buffer, s, r, o.log_path, o.full);
  }
  out << buffer.str();
  out.flush();
  if (r.error) {
    print(err, "fieldlens info: %s: %s (what loaded before it is shown above)\n",
          terminal_safe(o.log_path).c_str(), terminal_safe(r.error->message).c_str());
    return kExitFailure;
  }
  return kExitOk;
}

void add_info_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = root.add_subcommand(
      "info", "Summarise a game log (.rcg / .rcg.gz): teams, score, shows, play modes, goals");
  cmd->add_option("log", options->log_path, "Game log, text ULG4/5/6, plain or gzip")->required();
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->add_flag("--full", options->full,
                "Decode every show into the timeline, as the window does, and report its memory "
                "(without it the shows are counted by their cycles)");
  cmd->callback([&run, options] {
    run = [options] {
      options->progress = ::isatty(STDERR_FILENO) != 0;
      return run_info(*options, std::cout, std::cerr);
    };
  });
}

}  // namespace fieldlens::cli
