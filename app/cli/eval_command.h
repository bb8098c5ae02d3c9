#pragma once
// `fieldlens eval`: the paper's functions at one point, as JSON or a short table.
#include <iosfwd>
#include <optional>
#include <string>

namespace fieldlens::cli {

struct EvalOptions {
  double x = 0, y = 0;
  std::string side = "l";
  double f = 1, f_max = 1;
  std::optional<int> xi;
  std::optional<std::string> opponents;
  double d_unit = 1;
  double press_radius = 2;
  bool json = false;
};

// The values on `out`, bad arguments on `err`; returns the exit code (commands.h).
int run_eval(const EvalOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
