#pragma once
// The window's agent debug data: which folder of agent files goes with the game on screen
// (--agent-logs, File > Open agent logs, else the log's own folder when it holds agent files),
// opened off the UI thread once the game's team names are known, and the selected agent's
// belief-error series kept in step with the mind, the timeline and the selection.
#include <memory>
#include <optional>
#include <string>

#include "agentlog/debug_view_source.h"
#include "app/view/agent_mind_loader.h"
#include "app/view/belief_errors.h"
#include "app/view/frame_status.h"
#include "app/view/view_state.h"
#include "monitor/timeline.h"

namespace fieldlens::gui {

class AgentSession {
 public:
  // A folder (or a file in it) to open for the game on screen.
  void open(const std::string& path);
  // Once a loop turn, with the game on screen (`label`: its path, for the folder beside it) and
  // whether it is still loading. True when the panel or the layers have something new.
  bool update(const std::shared_ptr<const monitor::Timeline>& timeline, const std::string& label, bool loading,
              const view::ViewState& view);
  // Opening, or the selected agent's strip being computed: the loop wakes to look again.
  bool busy() const;
  void fill(view::FrameStatus& status) const;
  // Live: the debug port's messages (GameSession::debug_store), or null. Without agent files
  // for the game they are the mind (beliefs and drawings, no .log); `accepted` is its count of
  // messages, so a new one redraws and the belief-error strip follows the game as it grows.
  bool set_live(std::shared_ptr<const agentlog::DebugViewSource> live, std::uint64_t accepted);

 private:
  void start(const monitor::Timeline& timeline);
  std::shared_ptr<const view::AgentMind> live_mind() const;  // the debug port's, without files

  view::AgentMindLoader loader_;
  std::shared_ptr<const view::AgentMind> mind_;
  std::unique_ptr<view::BeliefErrorSeries> errors_;
  std::shared_ptr<const monitor::Timeline> errors_timeline_;
  std::optional<std::string> wanted_;  // a folder to open once the game's team names are in
  std::optional<std::string> label_;   // the game it was chosen for
  std::string status_;
  bool errors_done_ = false;
  std::shared_ptr<const agentlog::DebugViewSource> live_;
  std::uint64_t live_accepted_ = 0;
  std::size_t errors_shows_ = 0;  // the timeline's size when the strip was started
};

}  // namespace fieldlens::gui
