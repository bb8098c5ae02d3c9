// Server > Apply what-if: the commands the edits make, and through a live session to the
// loopback server exactly those datagrams reach the server's dedicated port (coach mode
// from game3's server_param: the ball by (move (ball) ..); game4 has none: a drop ball).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/gui/server_apply.h"
#include "app/view/what_if_apply.h"
#include "loopback_server.h"
#include "scene.h"

namespace fieldlens {
namespace {

using model::Side;

model::WhatIfLayer edits() {
  model::WhatIfLayer layer;
  layer.move_player({Side::Left, 7}, {-10, 20});
  layer.set_body({Side::Left, 7}, -45);
  layer.set_body({Side::Right, 10}, 135);  // turned only: stays where the base has it
  layer.remove_player({Side::Right, 4});
  layer.move_ball({10, 5});
  return layer;
}

TEST(ServerCommands, PlayersByDispplayerThenTheBallByCoachMoveOrDropBall) {
  const model::WorldState base = testing::attack_scene();
  const model::WhatIfLayer layer = edits();
  const model::WorldState edited = layer.apply(base);
  const model::Vec2 r10 = base.player(Side::Right, 10).position;
  const std::string r10_cmd = *monitor::format_move_player(Side::Right, 10, r10.x(), r10.y(), 135);
  const view::ServerApply coach = view::server_commands(layer, edited, true);
  EXPECT_EQ(coach.commands, (std::vector<std::string>{"(dispplayer 1 7 -160 320 -45)", r10_cmd, "(move (ball) 10 5)"}));
  ASSERT_EQ(coach.skipped.size(), 1u);
  EXPECT_EQ(coach.skipped[0].rfind("r4:", 0), 0u) << coach.skipped[0];
  const view::ServerApply plain = view::server_commands(layer, edited, false);
  EXPECT_EQ(plain.commands.back(), "(dispfoul 160 80 0)");
  EXPECT_TRUE(view::server_commands({}, base, true).commands.empty());
  // An added player moves its (possibly empty) slot: dispplayer needs no connected player.
  model::WhatIfLayer add;
  add.remove_player({Side::Left, 3});
  model::Player p = testing::attack_scene().player(Side::Left, 3);
  p.position = {1, 1};
  add.add_player(p);
  EXPECT_EQ(view::server_commands(add, add.apply(base), false).commands,
            (std::vector<std::string>{*monitor::format_move_player(Side::Left, 3, 1, 1, p.body_deg)}));
}

struct Game {
  const char* capture;
  bool coach;
};

class ApplyToLoopback : public ::testing::TestWithParam<Game> {};

TEST_P(ApplyToLoopback, ExactlyTheEditsCommandsReachTheServerPort) {
  const auto path = monitor::testing::fixture_path(GetParam().capture);
  if (!path) GTEST_SKIP() << "fixture " << GetParam().capture << " not found under FIELDLENS_FIXTURES_DIR";
  monitor::CaptureLoad load = monitor::load_capture(*path);
  ASSERT_FALSE(load.error) << load.error.value_or("");
  load.records.resize(std::min<std::size_t>(load.records.size(), 200));  // params and the first shows
  monitor::testing::LoopbackServer server(load.records);
  ASSERT_TRUE(server.start());
  gui::GameSession session;
  std::string error;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server.init_endpoint().port), error)) << error;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((session.timeline().empty() || !session.timeline().params().has_server) &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_FALSE(session.timeline().empty());
  EXPECT_EQ(view::coach_mode(session.timeline().params().server), GetParam().coach);

  const model::WorldState base = session.timeline().world(session.timeline().size() - 1);
  const model::WhatIfLayer layer = edits();
  const std::size_t before = server.received().size();
  const std::string report = gui::apply_to_server(session, layer, layer.apply(base));
  const auto expected = view::server_commands(layer, layer.apply(base), GetParam().coach).commands;
  ASSERT_EQ(expected.size(), 3u);
  EXPECT_NE(report.find("sent 3 commands"), std::string::npos) << report;
  EXPECT_NE(report.find(GetParam().coach ? "(move (ball) 10 5)" : "(dispfoul 160 80 0)"), std::string::npos);
  ASSERT_TRUE(server.wait_for_received(
      [&](const std::vector<monitor::testing::ReceivedCommand>& r) { return r.size() >= before + 3; },
      std::chrono::seconds(20)));
  session.disconnect();  // its (dispbye) is not part of the apply
  const auto received = server.received();
  std::vector<std::string> applied;
  for (std::size_t i = before; i < received.size(); ++i) {
    if (received[i].text.rfind("(dispbye)", 0) == 0 || received[i].text.rfind("(dispinit", 0) == 0) continue;
    EXPECT_FALSE(received[i].on_init_port) << received[i].text;
    applied.push_back(received[i].text);
  }
  std::vector<std::string> with_nul;
  for (const std::string& c : expected) with_nul.push_back(c + '\0');
  EXPECT_EQ(applied, with_nul);
}

INSTANTIATE_TEST_SUITE_P(Games, ApplyToLoopback,
                         ::testing::Values(Game{"game3_commands_monitor_v3.bin.gz", true},
                                           Game{"game4_nocoach_commands_monitor_v5.bin.gz", false}),
                         [](const auto& info) { return info.param.coach ? "CoachMode" : "NoCoachMode"; });

TEST(ApplyToServer, NotConnectedSendsNothing) {
  gui::GameSession session;
  session.open_sample();
  EXPECT_EQ(gui::apply_to_server(session, edits(), testing::attack_scene()), "apply: not connected to a server");
  EXPECT_EQ(gui::take_reply_line(session), "");
}

}  // namespace
}  // namespace fieldlens
