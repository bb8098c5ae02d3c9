// The window's agent session on game5_debug: the log's own folder found and opened once the log
// is in (the team names say each side), the selected agent's belief-error strip computed, and
// another game dropping the agents of the first. Skips without the fixture.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "agentlog/live_debug_store.h"
#include "app/gui/agent_session.h"
#include "app/view/agent_mind.h"
#include "monitor/rcg_reader.h"
#include "tests/support/capture_file.h"

namespace fieldlens::gui {
namespace {

const std::string kDir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";
const std::string kGame = kDir + "/game5_v6.rcg.gz";

// game5's log, or null when the fixture is absent.
std::shared_ptr<const monitor::Timeline> game5_timeline() {
  return std::filesystem::exists(kGame) ? monitor::load_rcg_file(kGame).timeline : nullptr;
}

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
  const auto timeline = game5_timeline();
  if (!timeline) GTEST_SKIP() << "fixture absent: " << kGame;
  AgentSession agent;
  view::ViewState view;
  view::FrameStatus status;
  // While the log loads nothing opens: the team names are not in yet.
  agent.update(timeline, kGame, true, view);
  agent.fill(status);
  EXPECT_EQ(status.agent, nullptr);
  EXPECT_TRUE(agent.busy());
  ASSERT_TRUE(turn_until(agent, timeline, kGame, view, status, [&] { return status.agent != nullptr; }))
      << status.agent_status;
  EXPECT_EQ(status.agent->players().size(), 22u);
  EXPECT_EQ(status.agent->folder(), kDir);
  view.selected = model::PlayerRef{model::Side::Right, 4};
  ASSERT_TRUE(turn_until(agent, timeline, kGame, view, status, [&] {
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

// Live: the debug port's store is the mind while the game has no agent files, its beliefs
// reach the panel and the strip; agent files opened for the game then win over it.
TEST(AgentSession, ALiveDebugPortIsTheMindUntilAgentFilesAreOpened) {
  const std::string capture = kDir + "/game5_debugserver.bin.gz";
  const auto timeline = std::filesystem::exists(capture) ? game5_timeline() : nullptr;
  if (!timeline) GTEST_SKIP() << "fixture absent: " << kDir;
  auto store = std::make_shared<agentlog::LiveDebugStore>();
  for (const auto& record : monitor::load_capture(capture).records) store->add(record.bytes);
  ASSERT_GT(store->counts().accepted, 9000u);
  AgentSession agent;
  view::ViewState view;
  view::FrameStatus status;
  EXPECT_TRUE(agent.set_live(store, store->counts().accepted));
  EXPECT_FALSE(agent.set_live(store, store->counts().accepted));  // nothing new: no redraw
  agent.update(timeline, "127.0.0.1:6000", false, view);  // the live game's label: no folder beside it
  agent.fill(status);
  ASSERT_NE(status.agent, nullptr);
  EXPECT_EQ(status.agent->views(), store.get());
  const model::PlayerRef right10{model::Side::Right, 10};
  const auto belief = status.agent->belief(right10, 50);
  ASSERT_TRUE(belief && belief->self);
  EXPECT_EQ(belief->self->unum, 10);
  EXPECT_LT(belief->self->pos.x(), 0.0);  // the right team's agent, turned to the server's frame (-2.23)
  view.selected = right10;
  ASSERT_TRUE(turn_until(agent, timeline, "127.0.0.1:6000", view, status, [&] {
    return status.belief_errors && status.belief_errors->done();
  }));
  EXPECT_FALSE(status.belief_errors->rows().empty());
  agent.open(kDir);
  ASSERT_TRUE(turn_until(agent, timeline, "127.0.0.1:6000", view, status, [&] {
    return status.agent && status.agent->players().size() == 22u;
  })) << status.agent_status;
  EXPECT_NE(status.agent->views(), store.get());
  // Losing the port keeps the files' mind.
  agent.set_live(nullptr, 0);
  agent.fill(status);
  ASSERT_NE(status.agent, nullptr);
  EXPECT_EQ(status.agent->players().size(), 22u);
}

TEST(AgentSession, AFolderWithoutAgentFilesSaysSoInThePanel) {
  const auto timeline = game5_timeline();
  if (!timeline) GTEST_SKIP() << "fixture absent: " << kGame;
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
