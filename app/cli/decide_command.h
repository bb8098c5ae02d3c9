#pragma once
// `fieldlens decide`: the model's decisions for one world (a log's show or a scene file),
// as JSON or a readable table.
#include <iosfwd>
#include <optional>
#include <string>

namespace fieldlens::cli {

struct DecideOptions {
  std::string log_path;
  std::string scene_path;
  std::string cycle;  // "N" or "N.K"
  std::string save_scene;
  bool json = false;
  std::optional<double> shoot_threshold, d_unit, press_radius, trust_threshold;
  std::optional<std::string> formation_l, formation_r;
};

// The decisions on `out`, faults and warnings on `err`; returns the exit code (commands.h).
int run_decide(const DecideOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
