#pragma once
// `fieldlens bench [NAME...] [--json] [--list]`: runs built-in benchmarks in-process and
// prints each one's median in ms.
#include <iosfwd>
#include <string>
#include <vector>

namespace fieldlens::cli {

struct BenchOptions {
  std::vector<std::string> names;  // empty: all
  bool json = false;
  bool list = false;
};

// The medians on `out`, faults on `err`; returns the exit code (commands.h).
int run_bench(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
