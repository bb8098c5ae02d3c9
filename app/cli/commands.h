#pragma once
// The `fieldlens` subcommands. Each add_*_command registers its options on the root
// app; when the user picks it, `run` is set to the command's body (its exit code).
#include <functional>
#include <string>

namespace CLI {
class App;
}
namespace fieldlens::gui {
struct LaunchTuning;
}

namespace fieldlens::cli {

using CommandRunner = std::function<int()>;

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work itself failed (I/O, bad log, ...)
inline constexpr int kExitBadUsage = 2;  // bad arguments

void add_eval_command(CLI::App& root, CommandRunner& run);
void add_bench_command(CLI::App& root, CommandRunner& run);
void add_info_command(CLI::App& root, CommandRunner& run);
void add_record_command(CLI::App& root, CommandRunner& run);
void add_render_command(CLI::App& root, CommandRunner& run);
void add_decide_command(CLI::App& root, CommandRunner& run);

// No subcommand: the GUI (or, without a display, one headless frame).
struct GuiOptions {
  std::string log_path;      // empty: the bundled sample game
  std::string connect_host;  // non-empty: connect live (HOST[:PORT])
  bool connect = false;
  int monitor_version = 5;   // (dispinit version N) for --connect: 1, 2 binary, 3..5 text
};
int run_gui(const GuiOptions& options, const gui::LaunchTuning& tuning);

}  // namespace fieldlens::cli
