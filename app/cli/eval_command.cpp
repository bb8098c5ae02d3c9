// Placeholder until the command is written: it says so and fails.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.h"

namespace fieldlens::cli {

void add_eval_command(CLI::App& root, CommandRunner& run) {
  root.add_subcommand("eval", "(not built yet)")->callback([&run] {
    run = [] {
      std::fprintf(stderr, "fieldlens eval: not built yet\n");
      return kExitFailure;
    };
  });
}

}  // namespace fieldlens::cli
