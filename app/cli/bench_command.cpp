// Placeholder until the command is written: it says so and fails.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.h"

namespace fieldlens::cli {

void add_bench_command(CLI::App& root, CommandRunner& run) {
  root.add_subcommand("bench", "(not built yet)")->callback([&run] {
    run = [] {
      std::fprintf(stderr, "fieldlens bench: not built yet\n");
      return kExitFailure;
    };
  });
}

}  // namespace fieldlens::cli
