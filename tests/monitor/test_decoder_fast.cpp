// The fast show scanner gives exactly what the general decoder gives, on real shows of
// every form (log v6, monitor v3/v4/v5), and declines what it does not know.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "monitor/fast_show.h"
#include "monitor/sexpr.h"
#include "monitor/show_decoder.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

bool bit_equal(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// operator== treats -0 == 0; the writer prints them differently, so compare bits too.
void expect_identical(const model::WorldState& a, const model::WorldState& b, const std::string& where) {
  ASSERT_EQ(a, b) << where;
  for (int s = 0; s < 22; ++s) {
    const model::Player& p = a.players[s];
    const model::Player& q = b.players[s];
    for (auto [x, y] : {std::pair{p.position.x(), q.position.x()}, {p.position.y(), q.position.y()},
                        {p.velocity.x(), q.velocity.x()}, {p.velocity.y(), q.velocity.y()},
                        {p.body_deg, q.body_deg}, {p.neck_deg, q.neck_deg}})
      ASSERT_TRUE(bit_equal(x, y)) << where << " slot " << s;
  }
  ASSERT_TRUE(bit_equal(a.ball.velocity.x(), b.ball.velocity.x())) << where;
}

void check_all(const std::vector<std::string>& shows, const std::string& name) {
  const std::array<model::Team, 2> teams{model::Team{"Ctx", 2, std::nullopt}, model::Team{}};
  int fast = 0;
  // Reused across shows, as apply_datagram reuses it: nothing of the previous show may stay.
  model::WorldState quick;
  for (std::size_t i = 0; i < shows.size(); ++i) {
    model::WorldState general;
    ASSERT_FALSE(decode_show(shows[i], general, model::PlayMode::PlayOn, teams)) << name << " " << i;
    bool pm = false, tm = false;
    if (fast_decode_show(shows[i], quick, model::PlayMode::PlayOn, teams, pm, tm)) {
      ++fast;
      expect_identical(general, quick, name + " show " + std::to_string(i));
    }
  }
  EXPECT_EQ(fast, static_cast<int>(shows.size())) << name << ": every real show takes the fast path";
}

TEST(DecoderFast, SameAsTheGeneralDecoderOnLogShows) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string log = test::gunzip_file(test::fixture_path("game4_short_v6.rcg.gz"));
  std::vector<std::string> shows;
  for (std::size_t at = 0; at < log.size();) {
    const std::size_t nl = std::min(log.find('\n', at), log.size());
    if (log.compare(at, 6, "(show ") == 0) shows.push_back(log.substr(at, nl - at));
    at = nl + 1;
  }
  ASSERT_EQ(shows.size(), 199u);
  check_all(shows, "game4 log");
}

// A damaged log may hold a number far outside int where a counter belongs ("(c 1e44 ..."):
// both decoders saturate it (converting it unsaturated is undefined behaviour, which the
// sanitizer build turns into a failure), and agree.
TEST(DecoderFast, CountersBeyondIntSaturateInBothDecoders) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string log = test::gunzip_file(test::fixture_path("game4_short_v6.rcg.gz"));
  const std::size_t at = log.find("\n(show 50 ");
  ASSERT_NE(at, std::string::npos);
  std::string show = log.substr(at + 1, log.find('\n', at + 1) - at - 1);
  const std::size_t c = show.find("(c 0 10 ");
  ASSERT_NE(c, std::string::npos);
  show.replace(c, 8, "(c 1e44 -1e44 ");
  const std::array<model::Team, 2> teams{};
  model::WorldState general, quick;
  ASSERT_FALSE(decode_show(show, general, model::PlayMode::PlayOn, teams));
  bool pm = false, tm = false;
  if (fast_decode_show(show, quick, model::PlayMode::PlayOn, teams, pm, tm)) {
    EXPECT_EQ(general, quick);
  }
  const auto& counters = general.player(model::Side::Left, 1).counters;
  EXPECT_EQ(counters[0], std::numeric_limits<int>::max());
  EXPECT_EQ(counters[1], std::numeric_limits<int>::min());
  EXPECT_EQ(sexpr::saturating_int(std::nan("")), 0);
  EXPECT_EQ(sexpr::saturating_int(-7.9), -7);
}

TEST(DecoderFast, SameAsTheGeneralDecoderOnMonitorShowsOfEveryVersion) {
  for (const char* name : {"nogame_mixed_monitor_v5.bin.gz", "game3_commands_monitor_v3.bin.gz",
                           "game4_nocoach_commands_monitor_v5.bin.gz"}) {
    FIELDLENS_REQUIRE_FIXTURE(name);
    std::vector<std::string> shows;
    for (const std::string& d : test::capture_datagrams(name))
      if (d.rfind("(show ", 0) == 0) shows.push_back(d);
    ASSERT_FALSE(shows.empty());
    check_all(shows, name);
  }
}

TEST(DecoderFast, DeclinesWhatItDoesNotKnowAndTheGeneralDecoderExplains) {
  model::WorldState w;
  bool pm = false, tm = false;
  const std::array<model::Team, 2> none{};
  // Parts in another order, an unknown part, a cut show: the general path decides.
  for (const char* text :
       {"(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (s 8000 1 1) (v h 90) (c 0 0 0 0 0 0 0 0 0 0 0)))",
        "(show 1 (xx 3) ((b) 0 0 0 0))", "(show 1 ((b) 0 0 0"}) {
    EXPECT_FALSE(fast_decode_show(text, w, model::PlayMode::PlayOn, none, pm, tm)) << text;
  }
  EXPECT_FALSE(decode_show(
      "(show 1 ((b) 0 0 0 0) ((l 1) 0 0x1 1 2 0 0 0 0 (s 8000 1 1) (v h 90) (c 0 0 0 0 0 0 0 0 0 0 0)))", w,
      model::PlayMode::PlayOn, none));
  const auto cut = decode_show("(show 1 ((b) 0 0 0", w, model::PlayMode::PlayOn, none);
  ASSERT_TRUE(cut);
  EXPECT_EQ(cut->offset, 18u);
}

TEST(DecoderFast, PointingPlayersAndPenaltyScores) {
  const std::string text =
      "(show 3 (pm 3) (tm A null 1 2 1 0 0 1) ((b) 1e-04 -0 0 0) ((r 7) 2 0x40001 1 2 3 4 720 -90 10.5 -3 "
      "(v l 60) (fp 3 45) (s 7999.53 0.84315 0.999999 130555) (f l 2) (c 1 2 3 4 5 6 7 8 9 10 11 12)))";
  model::WorldState general, quick;
  ASSERT_FALSE(decode_show(text, general, model::PlayMode::Null, {}));
  bool pm = false, tm = false;
  ASSERT_TRUE(fast_decode_show(text, quick, model::PlayMode::Null, {}, pm, tm));
  expect_identical(general, quick, "pointing");
  EXPECT_TRUE(pm && tm);
  const model::Player& p = quick.player(model::Side::Right, 7);
  ASSERT_TRUE(p.point_to);
  EXPECT_EQ(*p.point_to, model::Vec2(10.5, -3));
  EXPECT_EQ(p.body_deg, 720);
  EXPECT_EQ(p.state, 0x40001u);
  EXPECT_FALSE(p.view_high);
  EXPECT_EQ(p.counters[11], 12);
  EXPECT_EQ(quick.teams[1].name, "");
  ASSERT_TRUE(quick.teams[0].penalties);
  EXPECT_EQ(quick.teams[0].penalties->scored, 1);
  EXPECT_EQ(quick.teams[1].penalties->missed, 1);
  EXPECT_EQ(quick.play_mode, model::PlayMode::PlayOn);
}

// Counters are read as plain integers; any other spelling still goes through the number
// scan and is truncated like the general decoder does.
TEST(DecoderFast, CountersInOtherSpellingsMatchTheGeneralDecoder) {
  const std::string text =
      "(show 4 ((b) 0 0 0 0) ((l 1) 0 0x1 0 0 0 0 0 0 (v h 90) (s 8000 1 1) "
      "(c 2.0 1e1 -3 7.9 0 0 0 0 0 0 123456789 1234567890)))";
  model::WorldState general, quick;
  ASSERT_FALSE(decode_show(text, general, model::PlayMode::PlayOn, {}));
  bool pm = false, tm = false;
  ASSERT_TRUE(fast_decode_show(text, quick, model::PlayMode::PlayOn, {}, pm, tm));
  expect_identical(general, quick, "counters");
  const model::Player& p = quick.player(model::Side::Left, 1);
  EXPECT_EQ(p.counters[0], 2);
  EXPECT_EQ(p.counters[1], 10);
  EXPECT_EQ(p.counters[2], -3);
  EXPECT_EQ(p.counters[3], 7);
  EXPECT_EQ(p.counters[10], 123456789);
  EXPECT_EQ(p.counters[11], 1234567890);
}

}  // namespace
}  // namespace monitor
