// Server > Apply what-if: the commands the edits make, and through a live session to the
// loopback server exactly those datagrams reach the server's dedicated port (coach mode
// from game3's server_param: the ball by (move (ball) ..); game4 has none: a drop ball).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "app/gui/referee_reply.h"
#include "app/gui/server_apply.h"
#include "app/view/referee_commands.h"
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

TEST(RefereeCommands, DropBallFreeKicksAndCards) {
  using view::RefereeCall;
  const model::PlayerRef l5{Side::Left, 5};
  EXPECT_EQ(view::referee_command(RefereeCall::DropBall, {-10, -10}, l5), "(dispfoul -160 -160 0)");
  EXPECT_EQ(view::referee_command(RefereeCall::FreeKickLeft, {0, 0}, std::nullopt), "(dispfoul 0 0 1)");
  EXPECT_EQ(view::referee_command(RefereeCall::FreeKickRight, {20, 10}, std::nullopt), "(dispfoul 320 160 -1)");
  EXPECT_EQ(view::referee_command(RefereeCall::YellowCard, {0, 0}, l5), "(dispcard 1 5 yellow)");
  EXPECT_EQ(view::referee_command(RefereeCall::RedCard, {0, 0}, model::PlayerRef{Side::Right, 6}), "(dispcard -1 6 red)");
  EXPECT_FALSE(view::referee_command(RefereeCall::RedCard, {0, 0}, std::nullopt));  // cards need a player
  EXPECT_FALSE(view::referee_command(RefereeCall::DropBall, {std::nan(""), 0}, std::nullopt));
  EXPECT_FALSE(monitor::format_card(Side::Left, 12, monitor::Card::Yellow));
}

// game3's referee commands made from the pitch menu's calls, each sent when the capture
// reaches the show its recorder sent it after: the datagrams are the recorder's, byte for
// byte (.tx.jsonl), and the menu bar's line shows the referee calls the server answered with.
TEST(RefereeOnLoopback, Game3sCommandsAndTheServersReplies) {
  const auto path = monitor::testing::fixture_path("game3_commands_monitor_v3.bin.gz");
  const auto tx_path = monitor::testing::fixture_path("game3_commands_monitor_v3.tx.jsonl.gz");
  if (!path || !tx_path) GTEST_SKIP() << "fixture game3_commands_monitor_v3 not found under FIELDLENS_FIXTURES_DIR";
  monitor::CaptureLoad load = monitor::load_capture(*path);
  ASSERT_FALSE(load.error) << load.error.value_or("");
  std::string error;
  const std::vector<monitor::CaptureSend> sends = monitor::load_capture_sends(*tx_path, &error);
  ASSERT_FALSE(sends.empty()) << error;
  using view::RefereeCall;
  struct Action {
    int cycle;
    RefereeCall call;
    model::Vec2 at;
    std::optional<model::PlayerRef> player;
    const char* reply;
  };
  const std::vector<Action> actions = {
      {200, RefereeCall::FreeKickLeft, {0, 0}, std::nullopt, "server: (referee foul_r) (referee free_kick_l)"},
      {300, RefereeCall::FreeKickRight, {20, 10}, std::nullopt, "server: (referee foul_l) (referee free_kick_r)"},
      {400, RefereeCall::DropBall, {-10, -10}, std::nullopt, "server: (referee drop_ball) (referee play_on)"},
      {450, RefereeCall::DropBall, {125, 125}, std::nullopt, "server: (referee drop_ball) (referee play_on)"},
      {500, RefereeCall::YellowCard, {0, 0}, model::PlayerRef{Side::Left, 5}, "server: (referee yellow_card_l_5)"},
      {550, RefereeCall::YellowCard, {0, 0}, model::PlayerRef{Side::Left, 5},
       "server: (referee yellow_card_l_5) (referee red_card_l_5)"},
      {600, RefereeCall::RedCard, {0, 0}, model::PlayerRef{Side::Right, 6}, "server: (referee red_card_r_6)"},
  };
  // Where the capture holds each answer: the first referee call of that cycle.
  std::vector<std::size_t> answer_at;
  for (const Action& a : actions) {
    const std::string prefix = "(msg " + std::to_string(a.cycle) + " 1 \"(referee ";
    std::size_t i = 0;
    while (i < load.records.size() && load.records[i].bytes.rfind(prefix, 0) != 0) ++i;
    ASSERT_LT(i, load.records.size()) << prefix;
    answer_at.push_back(i);
  }
  load.records.resize(answer_at.back() + 40);
  monitor::testing::LoopbackServer server(load.records, {50});  // 50x the recorded spacing: no burst to drop
  server.pause_at(answer_at[0]);
  ASSERT_TRUE(server.start());
  gui::GameSession session;
  ASSERT_TRUE(session.connect("127.0.0.1:" + std::to_string(server.init_endpoint().port), error)) << error;
  gui::RefereeWatch watch;
  const auto newest_cycle = [&] {
    const monitor::Timeline& t = session.timeline();
    return t.empty() ? -1 : t.key(t.size() - 1).cycle;
  };
  const auto wait_until = [](const std::function<bool()>& done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return done();
  };
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const Action& a = actions[k];
    SCOPED_TRACE(a.cycle);
    ASSERT_TRUE(server.wait_for_sent(answer_at[k], std::chrono::seconds(20)));
    ASSERT_TRUE(wait_until([&] { return newest_cycle() == a.cycle; })) << "at cycle " << newest_cycle();
    const auto command = view::referee_command(a.call, a.at, a.player);
    ASSERT_TRUE(command);
    EXPECT_EQ(watch.send(session, *command), "sent " + *command);
    server.resume_until(k + 1 < actions.size() ? answer_at[k + 1] : load.records.size());
    std::string line;  // the calls of every take_line, under one "server: "
    ASSERT_TRUE(wait_until([&] {
      const std::string l = watch.take_line(session);
      if (!l.empty()) line += line.empty() ? l : l.substr(std::string("server:").size());
      return !watch.watching();
    }));
    EXPECT_EQ(line, a.reply);
  }
  ASSERT_TRUE(server.wait_for_received(
      [&](const std::vector<monitor::testing::ReceivedCommand>& r) { return r.size() >= actions.size() + 1; },
      std::chrono::seconds(20)));
  session.disconnect();
  std::vector<std::string> sent, recorded;
  for (const auto& r : server.received())
    if (r.text.rfind("(dispfoul", 0) == 0 || r.text.rfind("(dispcard", 0) == 0) sent.push_back(r.text);
  for (const monitor::CaptureSend& s : sends)
    if (s.data.rfind("(dispfoul", 0) == 0 || s.data.rfind("(dispcard", 0) == 0) recorded.push_back(s.data);
  EXPECT_EQ(sent, recorded);
  EXPECT_EQ(gui::RefereeWatch().send(session, "(dispfoul 0 0 0)"), "referee: not connected to a server");
}

TEST(ApplyToServer, NotConnectedSendsNothing) {
  gui::GameSession session;
  session.open_sample();
  EXPECT_EQ(gui::apply_to_server(session, edits(), testing::attack_scene()), "apply: not connected to a server");
  EXPECT_EQ(gui::take_reply_line(session), "");
}

}  // namespace
}  // namespace fieldlens
