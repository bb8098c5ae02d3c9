#pragma once
// `fieldlens render`: the GUI's frame of one cycle (or a series) to PNG, headless (EGL).
#include <iosfwd>
#include <optional>
#include <string>

namespace fieldlens::cli {

struct RenderOptions {
  std::string log_path;
  bool sample = false;
  std::string scene_path;
  std::optional<int> cycle;
  std::string cycles;  // A:B:STEP
  std::string size = "1280x800";
  std::string overlays;
  std::string xg_model;  // the xG heatmap's model file; "": the bundled one
  std::string select;
  bool ui = true;
  bool no_ui = false;
  bool stamina = false;
  std::string out;
  std::string out_dir;
  std::string agent_logs;  // a folder of TEAM-UNUM.log / .dcl: the agent / belief layers, the Agent panel
};

// Writes the PNG(s); their paths (or a count) on `out`, progress and faults on `err`.
// Returns the exit code (commands.h).
int run_render(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
