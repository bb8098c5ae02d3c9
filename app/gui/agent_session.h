#pragma once
// The window's agent debug data: which folder of agent files goes with the game on screen
// (--agent-logs, File > Open agent logs, else the log's own folder when it holds agent files),
// opened off the UI thread once the game's team names are known, and the selected agent's
// belief-error series kept in step with the mind, the timeline and the selection.
#include <memory>
#include <optional>
#include <string>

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

 private:
  void start(const monitor::Timeline& timeline);

  view::AgentMindLoader loader_;
  std::shared_ptr<const view::AgentMind> mind_;
  std::unique_ptr<view::BeliefErrorSeries> errors_;
  std::shared_ptr<const monitor::Timeline> errors_timeline_;
  std::optional<std::string> wanted_;  // a folder to open once the game's team names are in
  std::optional<std::string> label_;   // the game it was chosen for
  std::string status_;
  bool errors_done_ = false;
};

}  // namespace fieldlens::gui
