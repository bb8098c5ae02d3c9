#pragma once
// Finding agents' files by librcsc's names (TEAM-UNUM.log / .dcl, TEAM-coach.*, plain or .gz)
// in a directory or a list of paths, and opening a whole team's logs in parallel.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agentlog/dcl_file.h"
#include "agentlog/debug_log.h"
#include "model/side.h"

namespace agentlog {

inline constexpr int kCoachNumber = 12;  // as soccerwindow2 stores the coach

struct AgentFiles {
  std::string team;
  int unum = 0;  // 1..11, kCoachNumber for TEAM-coach
  std::string log_path;  // empty when absent
  std::string dcl_path;
};

// "HeliosR-10.log.gz" -> team HeliosR, unum 10, kind "log"; nothing for other names.
struct AgentFileName {
  std::string team;
  int unum = 0;
  bool dcl = false;
};
std::optional<AgentFileName> parse_agent_file_name(const std::string& file_name);

// Every agent file of `paths` (directories are listed, files taken as given), grouped by
// (team, unum), sorted. Names that are not agent files are listed in `ignored`.
std::vector<AgentFiles> find_agent_files(const std::vector<std::string>& paths, std::vector<std::string>& ignored);

// Each debug log of `files` opened and indexed, on `threads` threads (0: one per core).
std::vector<std::unique_ptr<DebugLog>> open_logs(const std::vector<std::string>& paths, unsigned threads = 0);

// The side of a team as its agents' .dcl self tokens say ('l' / 'r' in "(s l 1 ...)").
std::optional<model::Side> side_from_dcl(const DclFile& dcl);

}  // namespace agentlog
