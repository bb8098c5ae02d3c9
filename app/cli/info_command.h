#pragma once
// `fieldlens info LOG [--json]`: what a game log holds, and how long it took to load.
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::cli {

struct InfoOptions {
  std::string log_path;
  bool json = false;
  bool progress = false;  // "loading X: NN%" on `err` for big logs (the CLI: when stderr is a tty)
  // Decode every show into a timeline, as the window does (and report its memory); else the
  // shows are counted by their cycles (monitor::scan_rcg_file), several times faster.
  bool full = false;
};

// The summary as `info --json` prints it (through text::json_dump: log strings need not be
// UTF-8), and as its text (log strings through text::terminal_safe). `shows_decoded`: the
// loaded timeline holds every show (the last line then gives its memory).
nlohmann::json info_json(const monitor::LogSummary& summary, const monitor::LoadResult& loaded);
void print_info_text(std::ostream& out, const monitor::LogSummary& summary, const monitor::LoadResult& loaded,
                     const std::string& path, bool shows_decoded = true);

// The summary on `out`, faults on `err`; returns the exit code (commands.h).
int run_info(const InfoOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
