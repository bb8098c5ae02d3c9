#pragma once
// What the agents wrote about their own mind, opened for the window and the headless render:
// every player's librcsc debug log (both sides, indexed, decoded a cycle at a time) and
// their debug-server messages through a DebugViewSource (.dcl files here; a live debug port
// can stand in). GUI-free; immutable once opened, so any thread may read it.
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agentlog/debug_log.h"
#include "agentlog/debug_view_source.h"
#include "model/player.h"

namespace fieldlens::view {

struct AgentPlayer {
  model::PlayerRef player;  // unum 12: the coach
  std::string team;
  std::unique_ptr<agentlog::DebugLog> log;  // null when the player has no .log
  bool has_dcl = false;
};

class AgentMind {
 public:
  AgentMind(std::vector<AgentPlayer> players, std::shared_ptr<const agentlog::DebugViewSource> views,
            std::string folder, std::vector<std::string> problems);

  const std::vector<AgentPlayer>& players() const { return players_; }
  const AgentPlayer* player(model::PlayerRef ref) const;
  // The debug-server messages (null when no .dcl was opened).
  const agentlog::DebugViewSource* views() const { return views_.get(); }
  bool empty() const { return players_.empty(); }
  const std::string& folder() const { return folder_; }
  // What went wrong opening (a team without a side, files with faults): one line each.
  const std::vector<std::string>& problems() const { return problems_; }

  // The player's messages and shapes of every stopped step of `cycle` whose level & `levels`
  // != 0, shapes in the server's frame (right-side agents write theirs turned by 180 degrees).
  agentlog::CycleData cycle(model::PlayerRef ref, int cycle, agentlog::LevelMask levels) const;
  // What the agent believed at `cycle` (its last stopped step), in the server's frame.
  std::optional<agentlog::DebugView> belief(model::PlayerRef ref, int cycle) const;

 private:
  std::vector<AgentPlayer> players_;  // sorted by side (left first), then unum
  std::shared_ptr<const agentlog::DebugViewSource> views_;
  std::string folder_;
  std::vector<std::string> problems_;
};

// Files handled so far of all there are, while opening (another thread reads them).
struct AgentLoadProgress {
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> total{0};
};

// Opens every TEAM-UNUM.log / .dcl (plain or .gz) of `folder` on `threads` threads (0: one per
// core). A team's side comes from the game's team names (by side_index; empty when unknown),
// else from its .dcl self tokens, else it takes the side left free. Null, with `error`, when
// the folder holds no agent file.
std::shared_ptr<const AgentMind> load_agent_mind(const std::string& folder, const std::array<std::string, 2>& teams,
                                                 std::string& error, AgentLoadProgress* progress = nullptr,
                                                 unsigned threads = 0);

// The folder of a game log, when it holds agent files (librcsc's --log_dir beside the .rcg).
std::optional<std::string> agent_folder_beside(const std::string& log_path);

}  // namespace fieldlens::view
