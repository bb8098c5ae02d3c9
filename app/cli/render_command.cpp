// Placeholder until the command is written: it says so and fails.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.h"

namespace fieldlens::cli {

void add_render_command(CLI::App& root, CommandRunner& run) {
  root.add_subcommand("render", "(not built yet)")->callback([&run] {
    run = [] {
      std::fprintf(stderr, "fieldlens render: not built yet\n");
      return kExitFailure;
    };
  });
}

}  // namespace fieldlens::cli
