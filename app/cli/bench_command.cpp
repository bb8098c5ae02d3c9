// `fieldlens bench [NAME...] [--json]`: runs built-in benchmarks in-process and prints each
// one's median in ms.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/bench_registry.h"
#include "app/cli/commands.h"

namespace fieldlens::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> names;
  bool json = false;
  bool list = false;
};

int run_bench(const BenchOptions& o) {
  const std::vector<BenchCase>& cases = bench_cases();
  std::vector<const BenchCase*> chosen;
  for (const std::string& name : o.names) {
    const BenchCase* found = nullptr;
    for (const BenchCase& c : cases)
      if (c.name == name) found = &c;
    if (!found) {
      std::string valid;
      for (const BenchCase& c : cases) valid += (valid.empty() ? "" : ", ") + c.name;
      std::fprintf(stderr, "fieldlens bench: unknown benchmark '%s'; valid names: %s\n",
                   name.c_str(), valid.c_str());
      return kExitBadUsage;
    }
    chosen.push_back(found);
  }
  if (o.list) {
    for (const BenchCase& c : cases) std::printf("%-14s %s\n", c.name.c_str(), c.description.c_str());
    return kExitOk;
  }
  if (chosen.empty())
    for (const BenchCase& c : cases) chosen.push_back(&c);

  nlohmann::json out = nlohmann::json::object();
  for (const BenchCase* c : chosen) {
    const double ms = c->median_ms();
    if (o.json) {
      out[c->name] = ms;
    } else {
      std::printf("%-14s %10.3f ms  %s\n", c->name.c_str(), ms, c->description.c_str());
      std::fflush(stdout);
    }
  }
  if (o.json) std::cout << out.dump() << "\n";
  return kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = root.add_subcommand(
      "bench", "Run built-in benchmarks in-process and print each one's median in ms");
  cmd->add_option("names", options->names, "Benchmarks to run (default: all; see --list)");
  cmd->add_flag("--json", options->json, "Print {\"name\": median_ms, ...}");
  cmd->add_flag("--list", options->list, "List the benchmarks and exit");
  cmd->callback([&run, options] { run = [options] { return run_bench(*options); }; });
}

}  // namespace fieldlens::cli
