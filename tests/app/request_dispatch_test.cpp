// The window's requests that reach the game session, run headless: a log opened (recent
// files, the view back to its start, the what-if edits gone), a bad path changing nothing, the
// sandbox and a saved scene, and kick off / drop ball / a referee call reaching a live
// (loopback) server.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "app/gui/analysis_requests.h"
#include "app/gui/request_dispatch.h"
#include "tests/monitor/loopback_server.h"
#include "scene.h"

namespace fieldlens::gui {
namespace {

namespace fs = std::filesystem;

class RequestDispatch : public ::testing::Test {
 protected:
  void SetUp() override { session_.open_sample(); }
  void dispatch(const view::UiRequests& requests) {
    RequestTargets targets{session_, view_, settings_, status_, shown_, connect_host_, 5, &referee_};
    dispatch_requests(requests, targets);
  }
  void edit_something() {
    const model::ObjectRef l9 = model::ObjectRef::of(model::PlayerRef{model::Side::Left, 9});
    view_.what_if.begin_drag(l9, shown_.player(model::Side::Left, 9).position, shown_);
    view_.what_if.drag_to({0, 0});
    view_.what_if.end_drag();
    ASSERT_FALSE(view_.what_if.empty());
  }

  GameSession session_;
  view::ViewState view_;
  Settings settings_;
  view::FrameStatus status_;
  model::WorldState shown_ = testing::attack_scene();
  std::string connect_host_ = "127.0.0.1:6000";
  RefereeWatch referee_;
};

TEST_F(RequestDispatch, OpeningALogStartsItFromTheTopWithoutTheOldEdits) {
  const fs::path log = fs::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!fs::exists(log)) GTEST_SKIP() << "fixture missing: " << log;
  view_.current = 40;
  view_.playing = true;
  edit_something();
  view::UiRequests r;
  r.open_path = log.string();
  dispatch(r);
  EXPECT_EQ(session_.label(), log.string());
  EXPECT_EQ(view_.current, 0u);
  EXPECT_FALSE(view_.playing);
  EXPECT_TRUE(view_.what_if.empty());
  ASSERT_FALSE(settings_.recent_files.empty());
  EXPECT_EQ(settings_.recent_files.front(), log.string());
}

// The Analysis panel's click on a shot of another log (a folder's): that log opens, and the
// jump waits until the loading log holds the kick; File > Analyse folder starts its analysis.
TEST_F(RequestDispatch, AShotOfAnotherLogOpensItAndTheJumpWaitsForTheKick) {
  const fs::path log = fs::path(FIELDLENS_FIXTURES_DIR) / "game4_short_v6.rcg.gz";
  if (!fs::exists(log)) GTEST_SKIP() << "fixture missing: " << log;
  view::ShotAnalysis analysis;
  std::optional<view::ShotJump> pending;
  view::UiRequests r;
  r.show_shot = view::ShotJump{log.string(), 0, 150, {model::Side::Left, 10}, true};
  r.analyse_folder = log.string();
  RequestTargets targets{session_, view_, settings_, status_, shown_, connect_host_};
  dispatch_analysis_requests(r, targets, {analysis, pending});
  EXPECT_EQ(session_.label(), log.string());
  EXPECT_TRUE(view_.show_analysis_panel);
  for (int i = 0; i < 2000 && pending; ++i) {
    carry_out_pending_jump(pending, session_, view_);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(pending) << "the jump never happened";
  ASSERT_LT(view_.current, session_.source().size());
  EXPECT_EQ(session_.source().cycle(view_.current), 150);
  EXPECT_EQ(view_.selected, (model::PlayerRef{model::Side::Left, 10}));
  EXPECT_TRUE(view_.overlays[view::Overlay::Heatmap]);
  ASSERT_TRUE(analysis.wait(20000));
  ASSERT_NE(analysis.folder(), nullptr);
  EXPECT_EQ(analysis.folder()->games.size(), 1u);

  // A jump to a cycle the log does not hold is dropped once it has loaded.
  pending = view::ShotJump{log.string(), 0, 999999, {model::Side::Left, 10}, true};
  EXPECT_FALSE(carry_out_pending_jump(pending, session_, view_));
  EXPECT_FALSE(pending);
  EXPECT_EQ(session_.source().cycle(view_.current), 150);
}

TEST_F(RequestDispatch, ALogThatCannotBeOpenedChangesNothing) {
  const std::string label = session_.label();
  view_.current = 40;
  edit_something();
  view::UiRequests r;
  r.open_path = "/nonexistent/game.rcg";
  dispatch(r);
  EXPECT_EQ(session_.label(), label);
  EXPECT_EQ(view_.current, 40u);
  EXPECT_FALSE(view_.what_if.empty());
  EXPECT_TRUE(settings_.recent_files.empty());
}

TEST_F(RequestDispatch, TheSandboxOpensAndItsSceneIsSaved) {
  view::UiRequests r;
  r.open_sandbox = std::array<std::string, 2>{"4-4-2", "4-3-3"};
  dispatch(r);
  EXPECT_EQ(session_.label(), "sandbox 4-4-2 vs 4-3-3");
  ASSERT_EQ(session_.source().size(), 1u);
  const fs::path out = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "request_dispatch_scene.json";
  fs::remove(out);
  view::UiRequests save;
  save.save_scene = out.string();
  dispatch(save);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_GT(fs::file_size(out), 0u);
}

TEST_F(RequestDispatch, ARefereeCallWithoutAServerSaysSo) {
  view::UiRequests r;
  r.referee_command = "(dispfoul 0 0 -1)";
  dispatch(r);
  EXPECT_EQ(status_.server_reply, "referee: not connected to a server");
}

TEST_F(RequestDispatch, ConnectThenKickOffDropBallAndARefereeCallReachTheServer) {
  const auto path = monitor::testing::fixture_path("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!path) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5.bin.gz not found under FIELDLENS_FIXTURES_DIR";
  monitor::CaptureLoad load = monitor::load_capture(*path);
  ASSERT_FALSE(load.error) << load.error.value_or("");
  load.records.resize(std::min<std::size_t>(load.records.size(), 200));  // params and the first shows
  monitor::testing::LoopbackServer server(load.records);
  ASSERT_TRUE(server.start());
  connect_host_ = "127.0.0.1:" + std::to_string(server.init_endpoint().port);
  view_.follow_live = false;
  view::UiRequests connect;
  connect.connect = true;
  dispatch(connect);
  ASSERT_TRUE(session_.live());
  EXPECT_TRUE(view_.follow_live);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (session_.timeline().empty() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_FALSE(session_.timeline().empty());

  const std::size_t before = server.received().size();
  view::UiRequests r;
  r.kick_off = true;
  r.drop_ball = true;
  r.referee_command = "(dispfoul 0 0 -1)";  // game4's free kick for the right side at the centre
  shown_.ball.position = {10, 5};
  dispatch(r);
  EXPECT_EQ(status_.server_reply, "sent (dispfoul 0 0 -1)");
  ASSERT_TRUE(server.wait_for_received(
      [&](const std::vector<monitor::testing::ReceivedCommand>& got) { return got.size() >= before + 3; },
      std::chrono::seconds(20)));
  session_.disconnect();
  const auto received = server.received();
  std::vector<std::string> sent;
  for (std::size_t i = before; i < received.size(); ++i)
    if (received[i].text.rfind("(dispbye)", 0) != 0) sent.push_back(received[i].text);
  EXPECT_EQ(sent, (std::vector<std::string>{std::string("(dispstart)") + '\0', std::string("(dispfoul 160 80 0)") + '\0',
                                            std::string("(dispfoul 0 0 -1)") + '\0'}));
}

}  // namespace
}  // namespace fieldlens::gui
