// fieldlens: the GUI by default, scriptable subcommands otherwise.
#include <CLI/CLI.hpp>
#include <string>

#include "app/cli/commands.h"
#include "app/gui/huge_pages.h"
#include "app/gui/launch_tuning.h"

int main(int argc, char** argv) {
  using namespace fieldlens::cli;
  // Read once; the window and every command see only this (app/gui/launch_tuning.h).
  const fieldlens::gui::LaunchTuning tuning = fieldlens::gui::launch_tuning_from_environment();
  fieldlens::gui::apply_process_tuning(tuning);
  CLI::App root{"fieldlens: visual debugger and field analyser for RoboCup Soccer Simulation 2D"};
  root.require_subcommand(0, 1);
  root.fallthrough(false);
  root.set_version_flag("--version", std::string("fieldlens ") + FIELDLENS_VERSION);

  GuiOptions gui;
  root.add_option("log", gui.log_path, "Game log (.rcg or .rcg.gz) to open in the GUI");
  root.add_option("--connect", gui.connect_host, "Connect live to rcssserver as a monitor")
      ->expected(0, 1)
      ->default_str("127.0.0.1:6000");
  root.add_option("--monitor-version", gui.monitor_version,
                  "Monitor protocol for --connect: 1, 2 (binary) or 3, 4, 5 (text)")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();

  CommandRunner run;
  add_eval_command(root, run);
  add_bench_command(root, run);
  add_info_command(root, run);
  add_record_command(root, run);
  add_render_command(root, run);
  add_decide_command(root, run);

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? kExitOk : kExitBadUsage;
  }
  if (run) return run();
  if (tuning.huge_pages) fieldlens::gui::restart_with_huge_pages(argv);  // the window's launch: returns when done once
  gui.connect = root.count("--connect") > 0;
  if (gui.connect && gui.connect_host.empty()) gui.connect_host = "127.0.0.1:6000";
  return run_gui(gui, tuning);
}
