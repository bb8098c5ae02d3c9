#pragma once
// `fieldlens agentlog DIR|FILES... [--log GAME.rcg] --player SIDE UNUM --cycle C [--levels
// LIST|MASK] [--json]`: one agent's debug messages and shapes of a cycle (every stopped step),
// its belief from the .dcl in the server's frame and, with --log, the truth and the error.
// `fieldlens agentlog DIR --grep TEXT [--player SIDE UNUM]`: the (player, cycle) pairs whose
// messages hold TEXT, every log searched at once.
#include <iosfwd>
#include <string>
#include <vector>

namespace fieldlens::cli {

struct AgentlogOptions {
  std::vector<std::string> paths;  // directories and / or TEAM-UNUM.log / .dcl files
  std::string log_path;            // the game log, for the sides and the truth
  std::string side;                // "l" / "r" (also "left" / "right"); empty: no --player
  int unum = 0;                    // 1..11, 12 the coach
  int cycle = -1;
  std::string levels = "all";
  std::string grep;
  bool json = false;
  unsigned threads = 0;            // 0: one per core
};

// The result on `out`, faults on `err`; returns the exit code (commands.h): 1 when a file
// read had faults (what was valid is still printed), 2 for bad arguments.
int run_agentlog(const AgentlogOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fieldlens::cli
