// The window's agent session on game5_debug: the log's own folder found and opened once the log
// is in (the team names say each side), the selected agent's belief-error strip computed, and
// another game dropping the agents of the first. Skips without the fixture.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/gui/agent_session.h"
#include "app/view/agent_mind.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::gui {
namespace {

const std::string kDir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";

// Turns of the loop until `done` or ~20 s.
template <typename Done>
bool turn_until(AgentSession& agent, const std::shared_ptr<const monitor::Timeline>& timeline,
                const std::string& label, const view::ViewState& view, view::FrameStatus& status, Done done) {
  for (int i = 0; i < 4000; ++i) {
    agent.update(timeline, label, false, view);
    agent.fill(status);
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(AgentSession, OpensTheFolderBesideTheLogAndFollowsTheSelection) {
  const std::string game = kDir + "/game5_v6.rcg.gz";
  if (!std::filesystem::exists(game)) GTEST_SKIP() << "fixture absent: " << game;
  const std::shared_ptr<const monitor::Timeline> timeline = monitor::load_rcg_file(game).timeline;
  AgentSession agent;
  view::ViewState view;
  view::FrameStatus status;
  // While the log loads nothing opens: the team names are not in yet.
  agent.update(timeline, game, true, view);
  agent.fill(status);
  EXPECT_EQ(status.agent, nullptr);
  EXPECT_TRUE(agent.busy());
  ASSERT_TRUE(turn_until(agent, timeline, game, view, status, [&] { return status.agent != nullptr; }))
      << status.agent_status;
  EXPECT_EQ(status.agent->players().size(), 22u);
  EXPECT_EQ(status.agent->folder(), kDir);
  view.selected = model::PlayerRef{model::Side::Right, 4};
  ASSERT_TRUE(turn_until(agent, timeline, game, view, status, [&] {
    return status.belief_errors && status.belief_errors->done();
  }));
  EXPECT_EQ(status.belief_errors->player(), *view.selected);
  EXPECT_FALSE(status.belief_errors->rows().empty());
  // Another game without agent files beside it: nothing of the first game's agents stays.
  agent.update(timeline, "sample", false, view);
  agent.fill(status);
  EXPECT_EQ(status.agent, nullptr);
  EXPECT_EQ(status.belief_errors, nullptr);
  EXPECT_FALSE(agent.busy());
}

TEST(AgentSession, AFolderWithoutAgentFilesSaysSoInThePanel) {
  const std::string game = kDir + "/game5_v6.rcg.gz";
  if (!std::filesystem::exists(game)) GTEST_SKIP() << "fixture absent: " << game;
  const std::shared_ptr<const monitor::Timeline> timeline = monitor::load_rcg_file(game).timeline;
  AgentSession agent;
  view::ViewState view;
  view::FrameStatus status;
  agent.open(FIELDLENS_FIXTURES_DIR);
  ASSERT_TRUE(turn_until(agent, timeline, "sample", view, status, [&] { return !agent.busy(); }));
  EXPECT_EQ(status.agent, nullptr);
  EXPECT_NE(status.agent_status.find("no agent files"), std::string::npos) << status.agent_status;
}

}  // namespace
}  // namespace fieldlens::gui
