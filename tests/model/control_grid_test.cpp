// The vectorised float grid of dominance and pitch control (model/control_grid.h) against the
// double-precision reference (model/pitch_control.h) texel by texel: random 22-player worlds of
// heterogeneous types, moving and turned every way, at the window's grid sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/control_grid.h"
#include "model/float_math.h"

namespace model {
namespace {

PlayerTypes random_types(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  PlayerTypes types;
  for (int id = 0; id < 18; ++id) {
    PlayerType t = default_player_type();
    t.id = id;
    if (id > 0) {  // rcssserver's heterogeneous ranges
      t.player_speed_max = 1.05 + 0.1 * u(rng);
      t.dash_power_rate = 0.006 - 0.002 * u(rng);
      t.player_decay = 0.4 + 0.2 * u(rng);
      t.inertia_moment = 5 + 5 * u(rng);
      t.kickable_margin = 0.7 + 0.2 * u(rng);
      t.effort_max = 1.0 - 0.2 * u(rng);
    }
    types.push_back(t);
  }
  return types;
}

WorldState random_world(std::mt19937& rng, int left_count, int right_count) {
  std::uniform_real_distribution<double> x(-55, 55), y(-36, 36), v(-1, 1), body(-180, 180);
  std::uniform_int_distribution<int> type(0, 17);
  WorldState w;
  w.play_mode = PlayMode::PlayOn;
  for (Player& p : w.players) p.state = 0;
  for (const auto& [side, count] : {std::pair{Side::Left, left_count}, std::pair{Side::Right, right_count}})
    for (int unum = 1; unum <= count; ++unum) {
      Player& p = w.player(side, unum);
      p.side = side;
      p.unum = unum;
      p.state = player_state::kStand;
      p.position = {x(rng), y(rng)};
      p.velocity = unum % 3 == 0 ? Vec2{0, 0} : Vec2{v(rng), v(rng)};
      p.body_deg = body(rng);
      p.type_id = type(rng);
    }
  return w;
}

struct Worst {
  double diff = 0;
  int texels = 0;
};

Worst compare(std::span<const SideRunner> runners, const FieldGeometry& field, double cell, ControlValue value,
              Side attacking) {
  const FieldGrid ref = value == ControlValue::Margin ? dominance_grid(runners, field, cell)
                                                      : pitch_control_grid(runners, field, cell, attacking);
  ControlGridRequest q;
  q.pitch_length = field.pitch_length;
  q.pitch_width = field.pitch_width;
  q.width = ref.width;
  q.height = ref.height;
  q.value = value;
  q.attacking = attacking;
  std::vector<float> got;
  control_grid(runners, q, got);
  EXPECT_EQ(got.size(), ref.values.size());
  Worst worst;
  for (std::size_t k = 0; k < std::min(got.size(), ref.values.size()); ++k) {
    const double expected = ref.values[k];
    // Margins in cycles: float's relative precision on long times, as the shader's test allows.
    const double allowed = value == ControlValue::Margin ? 1e-4 * std::max(1.0, std::abs(expected)) : 1e-4;
    worst.diff = std::max(worst.diff, std::abs(got[k] - expected) / allowed * 1e-4);
    ++worst.texels;
  }
  return worst;
}

TEST(ControlGrid, MatchesTheReferenceOnRandomWorldsAtTheWindowsGrids) {
  std::mt19937 rng(20261220);
  const FieldGeometry field;
  for (int world = 0; world < 6; ++world) {
    const PlayerTypes types = random_types(rng);
    const auto runners = side_runners(random_world(rng, 11, 11), types);
    ASSERT_EQ(runners.size(), 22u);
    for (const double cell : {1.0, 0.4}) {
      for (const ControlValue value : {ControlValue::Margin, ControlValue::Probability}) {
        SCOPED_TRACE(testing::Message() << "world " << world << ", cell " << cell
                                        << (value == ControlValue::Margin ? ", margin" : ", P"));
        const Worst w = compare(runners, field, cell, value, world % 2 ? Side::Right : Side::Left);
        EXPECT_EQ(w.texels, cell == 1.0 ? 105 * 68 : 263 * 170);
        EXPECT_LE(w.diff, 1e-4);
      }
    }
  }
}

TEST(ControlGrid, SidesWithFewOrNoPlayersAndGridsOfOddSizes) {
  std::mt19937 rng(7);
  const PlayerTypes types = random_types(rng);
  FieldGeometry field;
  field.pitch_length = 100;
  field.pitch_width = 61;
  for (const auto& [left, right] : {std::pair{11, 0}, std::pair{0, 3}, std::pair{1, 1}, std::pair{0, 0}}) {
    SCOPED_TRACE(testing::Message() << left << " v " << right);
    const auto runners = side_runners(random_world(rng, left, right), types);
    EXPECT_LE(compare(runners, field, 0.7, ControlValue::Margin, Side::Left).diff, 1e-4);
    EXPECT_LE(compare(runners, field, 0.7, ControlValue::Probability, Side::Right).diff, 1e-4);
  }
  // Odd runners: no decay (every speed gone after any turn), no turning at all, one standing on a
  // texel centre, one far off the pitch.
  auto odd = side_runners(random_world(rng, 4, 4), types);
  odd[0].runner.decay = 0;
  odd[1].runner.turn_rate = 0;
  odd[2].runner.position = {-50 + 0.5 * 100.0 / 143, -30.5 + 0.5 * 61.0 / 87};  // texel (0, 0)'s centre (143 x 87)
  odd[3].runner.position = {400, -900};
  for (const ControlValue value : {ControlValue::Margin, ControlValue::Probability})
    EXPECT_LE(compare(odd, field, 0.7, value, Side::Left).diff, 1e-4);
  ControlGridRequest q;
  q.width = 3;
  q.height = 1;
  std::vector<float> nobody;
  control_grid({}, q, nobody);
  ASSERT_EQ(nobody.size(), 3u);
  EXPECT_EQ(nobody[0], 0.5f) << "nobody arrives: no lead either way";
  q.scale = 0;  // not a scale: the default one, not a NaN
  control_grid(side_runners(random_world(rng, 2, 2), types), q, nobody);
  for (const float p : nobody) EXPECT_TRUE(p >= 0 && p <= 1) << p;
}

// The grid's 2^x: within 2e-6 of exp2 over the range it is used on, clamped beyond, and a NaN
// comes out as 2^-126 (about 0), not an undefined conversion.
TEST(FloatMath, Exp2ApproxIsCloseAndTakesAnyInput) {
  double worst = 0;
  for (double x = -30; x <= 30; x += 0.0137) {
    const double want = std::exp2(x);
    worst = std::max(worst, std::abs(exp2_approx(static_cast<float>(x)) - want) / want);
  }
  EXPECT_LE(worst, 2e-6);
  EXPECT_FLOAT_EQ(exp2_approx(3.0f), 8.0f);
  EXPECT_FLOAT_EQ(exp2_approx(-1000.0f), exp2_approx(-126.0f));
  EXPECT_FLOAT_EQ(exp2_approx(1e30f), exp2_approx(126.0f));
  EXPECT_LE(exp2_approx(std::nanf("")), 1e-37f);
}

}  // namespace
}  // namespace model
