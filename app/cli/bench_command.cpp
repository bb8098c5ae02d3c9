// `fieldlens bench [NAME...] [--json]`: runs built-in benchmarks in-process and prints each
// one's median in ms.
#include "app/cli/bench_command.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli/bench_registry.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::cli {

int run_bench(const BenchOptions& o, std::ostream& out, std::ostream& err) {
  const std::vector<BenchCase>& cases = bench_cases();
  std::vector<const BenchCase*> chosen;
  for (const std::string& name : o.names) {
    const BenchCase* found = nullptr;
    for (const BenchCase& c : cases)
      if (c.name == name) found = &c;
    if (!found) {
      std::string valid;
      for (const BenchCase& c : cases) valid += (valid.empty() ? "" : ", ") + c.name;
      print(err, "fieldlens bench: unknown benchmark '%s'; valid names: %s\n",
            text::terminal_safe(name).c_str(), valid.c_str());
      return kExitBadUsage;
    }
    chosen.push_back(found);
  }
  if (o.list) {
    for (const BenchCase& c : cases) print(out, "%-14s %s\n", c.name.c_str(), c.description.c_str());
    return kExitOk;
  }
  if (chosen.empty())
    for (const BenchCase& c : cases) chosen.push_back(&c);

  nlohmann::json result = nlohmann::json::object();
  for (const BenchCase* c : chosen) {
    double ms = 0;
    try {  // a case that cannot run (no OpenGL, a bad $FIELDLENS_BENCH_LOG) says why, not abort()
      ms = c->median_ms();
    } catch (const std::exception& e) {
      print(err, "fieldlens bench: %s: %s\n", c->name.c_str(), text::terminal_safe(e.what()).c_str());
      return kExitFailure;
    }
    if (o.json)
      result[c->name] = ms;
    else
      print(out, "%-14s %10.3f ms  %s\n", c->name.c_str(), ms, c->description.c_str());
  }
  if (o.json) {
    out << text::json_dump(result) << "\n";
    out.flush();
  }
  return kExitOk;
}

void add_bench_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = root.add_subcommand(
      "bench", "Run built-in benchmarks in-process and print each one's median in ms");
  cmd->add_option("names", options->names, "Benchmarks to run (default: all; see --list)");
  cmd->add_flag("--json", options->json, "Print {\"name\": median_ms, ...}");
  cmd->add_flag("--list", options->list, "List the benchmarks and exit");
  cmd->callback([&run, options] { run = [options] { return run_bench(*options, std::cout, std::cerr); }; });
}

}  // namespace fieldlens::cli
