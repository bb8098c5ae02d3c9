// The agent drawings and belief layers and the Agent panel, headless, on the real game5_debug
// fixture: goldens of a right-side agent (its drawings turned to the server's frame) and of
// the panel; without debug data the overlays draw nothing. Skips without the fixture or EGL.
// A golden absent is written on the first run (LOOK at it); FIELDLENS_UPDATE_GOLDENS=1 rewrites.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/headless/headless_renderer.h"
#include "app/view/agent_mind.h"
#include "app/view/belief_errors.h"
#include "app/view/timeline_source.h"
#include "monitor/rcg_reader.h"
#include "golden_check.h"

namespace fieldlens {
namespace {

const std::string kDir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";

long differing(const headless::Image& a, const headless::Image& b) {
  return headless::compare_images(a, b, 0).differing;
}

class AgentLayers : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string game = kDir + "/game5_v6.rcg.gz";
    if (!std::filesystem::exists(game)) GTEST_SKIP() << "fixture absent: " << game;
    loaded_ = monitor::load_rcg_file(game);
    ASSERT_FALSE(loaded_.timeline->empty());
    const model::WorldState last = loaded_.timeline->world(loaded_.timeline->size() - 1);
    std::string error;
    mind_ = view::load_agent_mind(kDir, {last.teams[0].name, last.teams[1].name}, error);
    ASSERT_TRUE(mind_) << error;
    source_ = std::make_shared<view::TimelineSource>(loaded_.timeline);
  }
  view::ViewState view_at(int cycle, model::PlayerRef selected) const {
    view::ViewState view;
    view.current = *loaded_.timeline->index_of(cycle, 0);
    view.selected = selected;
    view.show_ui = false;
    view.overlays = {};
    view.overlays.set(view::Overlay::Agent, true);
    view.overlays.set(view::Overlay::Belief, true);
    return view;
  }

  monitor::LoadResult loaded_;
  std::shared_ptr<const view::AgentMind> mind_;
  std::shared_ptr<view::TimelineSource> source_;
};

TEST_F(AgentLayers, ARightSideAgentsDrawingsAndBeliefAndNothingWithoutDebugData) {
  std::string error;
  auto r = headless::HeadlessRenderer::create(640, 400, error);
  if (!r) GTEST_SKIP() << "no headless EGL here: " << error;
  view::FrameStatus status;
  status.source_label = "golden";
  view::ViewState view = view_at(150, {model::Side::Right, 9});
  const headless::Image none = r->render(view, *source_, status, 3);  // overlays on, no debug data
  view::ViewState plain = view;
  plain.overlays = {};
  EXPECT_EQ(differing(none, r->render(plain, *source_, status, 3)), 0) << "the overlays drew without debug data";
  status.agent = mind_.get();
  view.overlays.set(view::Overlay::Belief, false);
  const headless::Image drawings = r->render(view, *source_, status, 3);
  EXPECT_GT(differing(drawings, none), 50) << "the agent layer drew nothing";
  check_golden("agent_0150_r9_drawings", drawings, WhenAbsent::Write);
  view.overlays = {};
  view.overlays.set(view::Overlay::Belief, true);
  const headless::Image belief = r->render(view, *source_, status, 3);
  EXPECT_GT(differing(belief, none), 50) << "the belief layer drew nothing";
  check_golden("agent_0150_r9_belief", belief, WhenAbsent::Write);
  view.overlays.set(view::Overlay::Agent, true);
  view.agent_every_player = true;
  check_golden("agent_0150_every_player", r->render(view, *source_, status, 3), WhenAbsent::Write);
}

// The Agent panel beside the pitch: the messages of the cycle, levels, find box and the
// belief-error strip of the selected agent.
TEST_F(AgentLayers, TheAgentPanel) {
  std::string error;
  auto r = headless::HeadlessRenderer::create(1280, 800, error);
  if (!r) GTEST_SKIP() << "no headless EGL here: " << error;
  view::ViewState view = view_at(150, {model::Side::Left, 10});
  view.show_ui = true;
  view.show_inspector = false;
  view.side_panel_width = 480;
  view.belief_object = view::kBeliefBall;
  const view::BeliefErrorSeries errors(mind_, source_, *view.selected);
  ASSERT_TRUE(errors.wait(20000));
  view::FrameStatus status;
  status.source_label = "golden";
  status.agent = mind_.get();
  status.belief_errors = &errors;
  check_golden("agent_0150_l10_panel", r->render(view, *source_, status, 3), WhenAbsent::Write);
}

}  // namespace
}  // namespace fieldlens
