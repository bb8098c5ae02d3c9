// fieldlens: the GUI by default, scriptable subcommands otherwise.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli/commands.h"
#include "app/gui/huge_pages.h"
#include "app/gui/launch_tuning.h"
#include "text/safe_text.h"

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
  MonitorStyleOptions monitor_style;
  add_gui_options(root, gui, monitor_style);

  CommandRunner run;
  add_eval_command(root, run);
  add_bench_command(root, run);
  add_info_command(root, run);
  add_record_command(root, run);
  add_render_command(root, run);
  add_decide_command(root, run);
  add_analyse_command(root, run);
  add_agentlog_command(root, run);

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? kExitOk : kExitBadUsage;
  }
  if (run) {
    // The commands report every fault themselves; this is the last line of defence, so that
    // a fault they missed is a message and exit 1, never std::terminate's abort().
    try {
      return run();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fieldlens: internal error: %s\n", text::terminal_safe(e.what()).c_str());
      return kExitFailure;
    }
  }
  if (const auto error = finish_gui_options(root, monitor_style, gui)) {
    std::fprintf(stderr, "fieldlens: %s\n", error->c_str());
    return kExitBadUsage;
  }
  if (tuning.huge_pages) fieldlens::gui::restart_with_huge_pages(argv);  // the window's launch: returns when done once
  return run_gui(gui, tuning);
}
