#pragma once
// The `fieldlens` subcommands. Each add_*_command registers its options on the root
// app; when the user picks it, `run` is set to the command's body (its exit code).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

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
void add_analyse_command(CLI::App& root, CommandRunner& run);
void add_agentlog_command(CLI::App& root, CommandRunner& run);

// No subcommand: the GUI (or, without a display, one headless frame).
struct GuiOptions {
  std::string log_path;      // empty: the bundled sample game
  std::string connect_host;  // non-empty: connect live (HOST[:PORT])
  bool connect = false;
  int monitor_version = 5;   // (dispinit version N) for --connect: 1, 2 binary, 3..5 text
  bool auto_reconnect = true;               // after a silence, ask the server again
  int window_width = 0, window_height = 0;  // --geometry WxH; 0: the size saved last time
  // Live: where the agents' debug-server messages come in (--debug-host,
  // --debug-port; port 0: nowhere). finish_gui_options resolves the host into debug_ip.
  std::string debug_host = "127.0.0.1";
  int debug_port = 6032;
  std::uint32_t debug_ip = 0x7f000001;
  std::string agent_logs;  // --agent-logs DIR: the agents' TEAM-UNUM.log / .dcl
  std::string xg_model;                     // --xg-model FILE: the xG heatmap's model; "": the bundled one
};
int run_gui(const GuiOptions& options, const gui::LaunchTuning& tuning);
// The window options rcssmonitor users type (--server-host, --server-port, --auto-reconnect,
// --geometry) beside fieldlens's own (--connect). finish_gui_options folds them into
// `options` after parsing; it returns an error that names the option, or nothing.
struct MonitorStyleOptions {
  std::string server_host;
  int server_port = 0;
  std::string geometry;
};
void add_gui_options(CLI::App& root, GuiOptions& options, MonitorStyleOptions& monitor_style);
std::optional<std::string> finish_gui_options(const CLI::App& root, const MonitorStyleOptions& monitor_style,
                                              GuiOptions& options);
// "1600x1000" -> {1600, 1000}; nothing for anything else (sizes 100..16384).
std::optional<std::array<int, 2>> parse_geometry(std::string_view text);

}  // namespace fieldlens::cli
