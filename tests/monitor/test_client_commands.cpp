// The monitor commands format exactly as rcssserver parses them (protocol doc §5), and
// replies are recognised in both the msg-wrapped and the bare form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "monitor/monitor_commands.h"
#include "monitor/udp_socket.h"

namespace monitor {
namespace {

using model::Side;

TEST(MonitorCommands, FixedCommands) {
  EXPECT_EQ(format_dispinit(5), "(dispinit version 5)");
  EXPECT_EQ(format_dispinit(3), "(dispinit version 3)");
  EXPECT_EQ(format_dispstart(), "(dispstart)");
  EXPECT_EQ(format_dispbye(), "(dispbye)");
}

TEST(MonitorCommands, DropBallIsDispfoulSideZeroInSixteenthsOfAMetre) {
  // The doc's observed example: (dispfoul 160 80 0) put the ball at (10, 5).
  EXPECT_EQ(format_drop_ball(10, 5), "(dispfoul 160 80 0)");
  EXPECT_EQ(format_drop_ball(-10, -10), "(dispfoul -160 -160 0)");
  EXPECT_EQ(format_drop_ball(0.03, -0.03), "(dispfoul 0 0 0)");  // rounds, no "-0"
}

TEST(MonitorCommands, FreeKickNamesTheSideThatGetsTheKick) {
  EXPECT_EQ(format_free_kick(0, 0, Side::Left), "(dispfoul 0 0 1)");
  EXPECT_EQ(format_free_kick(20, 10, Side::Right), "(dispfoul 320 160 -1)");
}

TEST(MonitorCommands, MovePlayerIsFiveIntegers) {
  // The fixtures' game4 commands, from metres and degrees.
  EXPECT_EQ(format_move_player(Side::Left, 7, -10, 20, -45), "(dispplayer 1 7 -160 320 -45)");
  EXPECT_EQ(format_move_player(Side::Right, 10, 30, -30, 135),
            "(dispplayer -1 10 480 -480 135)");
  EXPECT_EQ(format_move_player(Side::Left, 3, 1, 1, 720), "(dispplayer 1 3 16 16 720)");
  EXPECT_EQ(format_move_player(Side::Left, 1, 0.3, 0, 44.6), "(dispplayer 1 1 5 0 45)");
}

TEST(MonitorCommands, MovePlayerRejectsWhatTheServerWouldNot) {
  EXPECT_FALSE(format_move_player(Side::Left, 0, 0, 0, 0));
  EXPECT_FALSE(format_move_player(Side::Left, 12, 0, 0, 0));
  EXPECT_FALSE(format_move_player(Side::Left, 1, std::nan(""), 0, 0));
  EXPECT_FALSE(format_move_player(Side::Left, 1, 0, 0, std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(format_drop_ball(std::nan(""), 0));
  EXPECT_FALSE(format_free_kick(0, std::numeric_limits<double>::infinity(), Side::Left));
}

TEST(MonitorCommands, CoachMoveBallIsInMetres) {
  EXPECT_EQ(format_move_ball(10, 10), "(move (ball) 10 10)");
  EXPECT_EQ(format_move_ball(-30.5, 0.25), "(move (ball) -30.5 0.25)");
  EXPECT_EQ(format_move_ball(-0.0, 0), "(move (ball) 0 0)");
  EXPECT_FALSE(format_move_ball(std::nan(""), 1));
}

TEST(MonitorCommands, Compression) {
  EXPECT_EQ(format_compression(3), "(compression 3)");
  EXPECT_EQ(format_compression(0), "(compression 0)");
  EXPECT_EQ(format_compression(-1), "(compression -1)");
  EXPECT_FALSE(format_compression(10));
}

TEST(MonitorCommands, HugePositionsStayIntegers) {
  EXPECT_EQ(format_drop_ball(2000, 2000), "(dispfoul 32000 32000 0)");
  EXPECT_EQ(format_drop_ball(1e300, -1e300), "(dispfoul 1000000 -1000000 0)");
}

TEST(ServerReplies, MsgWrappedReplies) {
  // Real datagrams from nogame_commands_monitor_v5.
  const auto error = parse_server_reply(std::string("(msg 0 1 \"(error illegal_command_form)\")\0", 41));
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind, ServerReply::Kind::Error);
  EXPECT_EQ(error->text, "(error illegal_command_form)");
  EXPECT_EQ(error->cycle, 0);
  EXPECT_FALSE(error->bare());

  const auto warning = parse_server_reply("(msg 0 1 \"(warning message_not_null_terminated)\")");
  ASSERT_TRUE(warning);
  EXPECT_EQ(warning->kind, ServerReply::Kind::Warning);

  const auto ok = parse_server_reply(std::string("(msg 8 1 \"(ok compression 3)\")\0", 31));
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->kind, ServerReply::Kind::Ok);
  EXPECT_EQ(ok->text, "(ok compression 3)");
  EXPECT_EQ(ok->cycle, 8);

  const auto check = parse_server_reply("(msg 950 1 \"(ok check_ball 950 in_field)\")");
  ASSERT_TRUE(check);
  EXPECT_EQ(check->cycle, 950);
}

TEST(ServerReplies, BareRepliesFromTheInitPort) {
  const auto r = parse_server_reply(std::string("(error only_init_allowed_on_init_port)\0", 39));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, ServerReply::Kind::Error);
  EXPECT_EQ(r->text, "(error only_init_allowed_on_init_port)");
  EXPECT_TRUE(r->bare());
  EXPECT_TRUE(parse_server_reply("(error illegal_client_version)"));
}

TEST(ServerReplies, OtherTrafficIsNotAReply) {
  EXPECT_FALSE(parse_server_reply("(msg 0 1 \"(change_player_type l 1 goalie)\")"));
  EXPECT_FALSE(parse_server_reply("(msg 12 1 \"(referee foul_r)\")"));
  EXPECT_FALSE(parse_server_reply("(show 0 (pm 1))"));
  EXPECT_FALSE(parse_server_reply("(server_param (goal_width 14.02))"));
  EXPECT_FALSE(parse_server_reply(""));
  EXPECT_FALSE(parse_server_reply("(msg"));
  EXPECT_FALSE(parse_server_reply("(msg 1 1 \")"));
  EXPECT_FALSE(parse_server_reply("(msg x 1 \"(ok)\")"));
  EXPECT_FALSE(parse_server_reply("(okay)"));
}

}  // namespace
}  // namespace monitor

namespace monitor {
namespace {

TEST(Endpoint, HostAndOptionalPort) {
  const auto full = parse_endpoint("127.0.0.1:6001", 6000);
  ASSERT_TRUE(full.endpoint) << full.error;
  EXPECT_EQ(full.endpoint->ip, kLoopbackIp);
  EXPECT_EQ(full.endpoint->port, 6001);
  EXPECT_EQ(to_string(*full.endpoint), "127.0.0.1:6001");

  const auto bare = parse_endpoint("10.1.2.3", 6000);
  ASSERT_TRUE(bare.endpoint);
  EXPECT_EQ(bare.endpoint->ip, 0x0a010203u);
  EXPECT_EQ(bare.endpoint->port, 6000);

  const auto named = parse_endpoint("localhost:6000", 6000);
  ASSERT_TRUE(named.endpoint) << named.error;
  EXPECT_EQ(named.endpoint->ip >> 24, 127u);
}

TEST(Endpoint, BadInputNamesWhatIsWrong) {
  for (const char* bad : {"127.0.0.1:", "127.0.0.1:0", "127.0.0.1:65536", "127.0.0.1:60x",
                          "127.0.0.1:-1", ":6000", ""}) {
    const auto parsed = parse_endpoint(bad, 6000);
    EXPECT_FALSE(parsed.endpoint) << bad;
    EXPECT_FALSE(parsed.error.empty()) << bad;
  }
  EXPECT_NE(parse_endpoint("127.0.0.1:99999", 6000).error.find("99999"), std::string::npos);
  EXPECT_NE(parse_endpoint("no-such-host.invalid", 6000).error.find("no-such-host.invalid"),
            std::string::npos);
}

}  // namespace
}  // namespace monitor
