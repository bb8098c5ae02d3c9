#include "app/gui/agent_session.h"

#include <cstdio>
#include <filesystem>

#include "app/view/timeline_source.h"
#include "text/safe_text.h"

namespace fieldlens::gui {

void AgentSession::open(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p(path);
  std::filesystem::path folder = std::filesystem::is_regular_file(p, ec) ? p.parent_path() : p;
  if (folder.empty()) folder = std::filesystem::current_path(ec);  // a bare file name: the working folder
  wanted_ = folder.string();
}

void AgentSession::start(const monitor::Timeline& timeline) {
  std::array<std::string, 2> teams;
  if (!timeline.empty()) {
    const model::WorldState last = timeline.world(timeline.size() - 1);
    teams = {last.teams[0].name, last.teams[1].name};
  }
  loader_.start(*wanted_, teams);
  wanted_.reset();
}

bool AgentSession::update(const std::shared_ptr<const monitor::Timeline>& timeline, const std::string& label,
                          bool loading, const view::ViewState& view) {
  bool changed = false;
  if (label_ != label) {  // another game: a folder asked for and not opened yet, else the one beside it
    label_ = label;
    mind_ = live_mind();
    errors_.reset();
    status_.clear();
    changed = true;
    std::error_code ec;
    if (!wanted_ && std::filesystem::is_regular_file(label, ec))
      if (const auto beside = view::agent_folder_beside(label)) wanted_ = *beside;
  }
  if (wanted_ && !loading) start(*timeline);  // after the log: the team names say each side
  const std::string line = loader_.status_line();
  if (!line.empty() && line != status_) {
    status_ = line;
    changed = true;
  }
  if (auto taken = loader_.take()) {
    mind_ = std::move(*taken);
    status_.clear();
    if (auto error = loader_.take_error()) status_ = "agent logs: " + *error;
    if (mind_)
      for (const std::string& problem : mind_->problems())
        std::fprintf(stderr, "fieldlens: agent logs: %s\n", text::terminal_safe(problem).c_str());
    errors_.reset();
    changed = true;
  }
  const bool want_errors = mind_ && view.selected && view.show_ui && view.show_agent_panel;
  if (!want_errors) {
    errors_.reset();
  } else if (!errors_ || errors_->mind() != mind_.get() || errors_timeline_ != timeline ||
             !(errors_->player() == *view.selected) ||
             (live_ && mind_->views() == live_.get() && errors_done_ && timeline->size() >= errors_shows_ + 50)) {
    errors_.reset();  // its thread stops before the next one starts
    errors_timeline_ = timeline;
    errors_shows_ = timeline->size();
    errors_ = std::make_unique<view::BeliefErrorSeries>(mind_, std::make_shared<view::TimelineSource>(timeline),
                                                        *view.selected);
    errors_done_ = false;
    changed = true;
  }
  if (errors_ && !errors_done_ && errors_->done()) {
    errors_done_ = true;
    changed = true;
  }
  return changed;
}

std::shared_ptr<const view::AgentMind> AgentSession::live_mind() const {
  if (!live_) return nullptr;
  return std::make_shared<const view::AgentMind>(std::vector<view::AgentPlayer>{}, live_, "debug port",
                                                 std::vector<std::string>{});
}

bool AgentSession::set_live(std::shared_ptr<const agentlog::DebugViewSource> live, std::uint64_t accepted) {
  const bool files = mind_ && mind_->views() != live_.get() && mind_->views() != nullptr;
  bool changed = false;
  if (live != live_) {
    live_ = std::move(live);
    if (!files) {  // agent files for this game win over the port
      mind_ = live_mind();
      errors_.reset();
    }
    changed = true;
  }
  if (accepted != live_accepted_) {
    live_accepted_ = accepted;
    changed = true;
  }
  return changed;
}

bool AgentSession::busy() const { return loader_.loading() || wanted_ || (errors_ && !errors_->done()); }

void AgentSession::fill(view::FrameStatus& status) const {
  status.agent = mind_.get();
  status.belief_errors = errors_.get();
  status.agent_status = status_;
}

}  // namespace fieldlens::gui
