// The calibration module against values worked out by hand (the arithmetic is in the comments).
#include "model/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/xg_field.h"
#include "model/xg_model.h"

namespace model {
namespace {

// Four shots: S 0.1, 0.4, 0.35, 0.8; goals the last two.
const std::vector<double> kS = {0.1, 0.4, 0.35, 0.8};
const std::vector<std::uint8_t> kGoals = {0, 0, 1, 1};

TEST(Calibration, AucFromRanksWithTiesAsHalf) {
  // Goal/non-goal pairs: 0.35>0.1 yes, 0.35>0.4 no, 0.8>0.1 yes, 0.8>0.4 yes: 3 of 4.
  EXPECT_DOUBLE_EQ(auc(kS, kGoals), 0.75);
  const std::vector<double> tied = {0.5, 0.5, 0.2};
  const std::vector<std::uint8_t> g = {1, 0, 0};
  EXPECT_DOUBLE_EQ(auc(tied, g), 0.75);  // (0.5 + 1) / 2
  EXPECT_TRUE(std::isnan(auc(tied, std::vector<std::uint8_t>{0, 0, 0})));
}

TEST(Calibration, BrierAndLogLossClipped) {
  // (0.1^2 + 0.4^2 + 0.65^2 + 0.2^2) / 4 = 0.158125
  EXPECT_NEAR(brier_score(kS, kGoals), 0.158125, 1e-15);
  // -(ln 0.9 + ln 0.6 + ln 0.35 + ln 0.8) / 4
  EXPECT_NEAR(log_loss(kS, kGoals), 0.47228795380917615, 1e-14);
  // A goal at S = 0 costs -ln(1e-6) = 13.815511, not infinity.
  EXPECT_NEAR(log_loss(std::vector<double>{0.0}, std::vector<std::uint8_t>{1}), 13.815510557964274, 1e-9);
}

TEST(Calibration, ReliabilityBinsOnHalfDecades) {
  const std::vector<ReliabilityBin> bins = reliability(kS, kGoals);
  ASSERT_EQ(bins.size(), 10u);
  EXPECT_NEAR(bins[0].lo, 1e-5, 1e-18);
  EXPECT_NEAR(bins[9].hi, 1.0, 1e-12);
  // log10 0.1 = -1: bin 8 = [10^-1, 10^-0.5); 0.35, 0.4 and 0.8 are in bin 9.
  EXPECT_EQ(bins[8].n, 1);
  EXPECT_NEAR(bins[8].mean_s, 0.1, 1e-15);
  EXPECT_EQ(bins[8].goal_rate, 0.0);
  EXPECT_EQ(bins[9].n, 3);
  EXPECT_NEAR(bins[9].mean_s, (0.4 + 0.35 + 0.8) / 3, 1e-15);
  EXPECT_NEAR(bins[9].goal_rate, 2.0 / 3, 1e-15);
  for (int b = 0; b < 8; ++b) EXPECT_EQ(bins[b].n, 0);
}

TEST(Calibration, ThresholdOfLargestTprMinusFpr) {
  // Descending: 0.8 (goal) J = 0.5 - 0; 0.4 J = 0.5 - 0.5; 0.35 J = 1 - 0.5; 0.1 J = 0.
  // 0.8 and 0.35 tie at 0.5: the higher one.
  const Threshold t = best_threshold(kS, kGoals);
  EXPECT_DOUBLE_EQ(t.threshold, 0.8);
  EXPECT_DOUBLE_EQ(t.tpr_minus_fpr, 0.5);
}

TEST(Calibration, FittedDUnitOfAGoalAndAMissAtOnePoint) {
  // One goal and one miss 10 m from the line, alpha = pi, f = f_max, xi = 0: the loss
  // -ln S - ln(1 - S) is least at S = 0.5. With u = 1/(1+d), S = u + u^2 - u^3 = 0.5 at
  // u = 0.4030317, d = 1.4811943, so d_unit = 10 / d = 6.7513087 m.
  ShotSample s;
  s.goal_line_m = 10;
  s.alpha = std::numbers::pi;
  std::vector<ShotSample> samples = {s, s};
  samples[0].goal = true;
  const DUnitFit fit = fit_d_unit(samples);
  EXPECT_NEAR(fit.d_unit, 6.7513087, 1e-4);
  EXPECT_NEAR(fit.log_loss, std::log(2.0), 1e-9);
}

TEST(Calibration, LogisticFitOfABinaryFeature) {
  // x = 0: 1 goal in 4, x = 1: 3 in 4. The maximum likelihood: intercept logit(1/4) =
  // -ln 3, slope logit(3/4) - logit(1/4) = 2 ln 3.
  Eigen::MatrixXd x(8, 1);
  x << 0, 0, 0, 0, 1, 1, 1, 1;
  Eigen::VectorXd y(8);
  y << 1, 0, 0, 0, 1, 1, 1, 0;
  const Eigen::VectorXd c = fit_logistic(x, y, 0.0);
  EXPECT_NEAR(c(0), -std::log(3.0), 1e-8);
  EXPECT_NEAR(c(1), 2 * std::log(3.0), 1e-8);
  // The same data as two games: each game is predicted by a fit on the other, which is the
  // same fit, so the held-out log loss is -(6 ln 3/4 + 2 ln 1/4) / 8 = 0.5623351.
  Eigen::MatrixXd x2(16, 1);
  x2 << x, x;
  Eigen::VectorXd y2(16);
  y2 << y, y;
  std::vector<int> games(16, 0);
  for (int i = 8; i < 16; ++i) games[i] = 1;
  const std::vector<double> p = leave_one_game_out(x2, y2, games, 0.0);
  std::vector<std::uint8_t> g;
  for (int i = 0; i < 16; ++i) g.push_back(y2(i) > 0.5);
  EXPECT_NEAR(log_loss(p, g), 0.5623351446188083, 1e-8);
}

TEST(Calibration, NoCrossValidatedFigureFromOneGame) {
  std::vector<ShotSample> samples(6);
  for (int i = 0; i < 6; ++i) samples[i].goal = i % 2, samples[i].distance_m = i, samples[i].alpha = 0.1 * i;
  const Calibration one = calibrate(samples);
  EXPECT_TRUE(std::isnan(one.baselines.at("distance").auc));
  for (int i = 3; i < 6; ++i) samples[i].game = 1;
  const Calibration two = calibrate(samples);
  EXPECT_FALSE(std::isnan(two.baselines.at("distance").log_loss));
  const Calibration none = calibrate({});
  EXPECT_TRUE(std::isnan(none.fit.d_unit));
  EXPECT_TRUE(std::isnan(none.log_loss));
}

TEST(XgModel, JsonRoundTripAndErrors) {
  XgModel m;
  m.features = feature_names(FeatureSet::Xg);
  m.intercept = -1.25;
  m.coefficients = {-0.1, 0.8, -0.3, 0.05, 0.01, 1.5};
  m.shots = 300;
  m.goals = 43;
  std::string error;
  const auto back = parse_xg_model(xg_model_json(m), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, m);
  // p = 1 / (1 + exp(-z)), z = -1.25 - 0.1*10 + 0.8*1 - 0.3*1 + 0.05*2 + 0.01*10 + 1.5*0.5 = -0.8
  ShotSample s;
  s.goal_line_m = 10, s.alpha = 1, s.xi = 1, s.goalie_line_m = 2, s.goalie_shooter_m = 10, s.open_angle = 0.5;
  EXPECT_NEAR(xg_probability(m, s), 1 / (1 + std::exp(0.8)), 1e-12);
  EXPECT_FALSE(parse_xg_model("{\"format\": \"fieldlens-xg\", \"version\": 1}", &error));
  EXPECT_NE(error.find("/features"), std::string::npos);
  EXPECT_FALSE(parse_xg_model("not json", &error));
  EXPECT_NE(xg_model_json(m).find("\"version\": 1"), std::string::npos) << "no range: written as version 1";
}

// Whatever a model file holds, reading it gives a model or an error, never an exception: every
// field with the wrong type, and a valid file's bytes cut, flipped and replaced at random.
TEST(XgModel, AnyFileReadsAsAModelOrAnErrorNeverAThrow) {
  XgModel m;
  m.features = feature_names(FeatureSet::Xg);
  m.coefficients = {1, 2, 3, 4, 5, 6};
  m.lower = {0, 0, 0, 0, 0, 0};
  m.upper = {1, 1, 1, 1, 1, 1};
  const std::string valid = xg_model_json(m);
  std::string error;
  for (const char* key : {"format", "version", "features", "intercept", "coefficients", "fitted_on", "range"})
    for (const char* value : {"5", "\"x\"", "null", "[]", "{}", "[1, \"a\"]", "1e400", "-7"}) {
      nlohmann::json j = nlohmann::json::parse(valid);
      j[key] = nlohmann::json::parse(value, nullptr, false);
      EXPECT_NO_THROW(parse_xg_model(j.dump(), &error)) << key << " = " << value;
    }
  EXPECT_FALSE(parse_xg_model(R"({"format": 5})", &error));
  EXPECT_NE(error.find("/format"), std::string::npos) << error;
  std::mt19937 rng(16);
  for (int round = 0; round < 3000; ++round) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[at] = static_cast<char>(rng()); break;
        case 1: text.erase(at, 1 + rng() % 8); break;
        default: text.insert(at, 1, "{}[]\",:0e-\"\\"[rng() % 12]);
      }
    }
    EXPECT_NO_THROW(parse_xg_model(text, &error)) << text;
  }
}

// A fitted model keeps its shots' extent of each feature (version 2) and takes a feature outside
// it at its edge: a shot from further than any it was fitted on is priced as the furthest one.
TEST(XgModel, HoldsEachFeatureToTheRangeItWasFittedOn) {
  std::vector<ShotSample> shots;
  for (int i = 0; i < 40; ++i) {
    ShotSample s;
    s.goal_line_m = 4 + 0.5 * i;  // 4 .. 23.5 m
    s.alpha = 1.2 - 0.025 * i;
    s.xi = i % 3;
    s.goalie_line_m = 1 + 0.1 * i;
    s.goalie_shooter_m = 3 + 0.4 * i;
    s.open_angle = 0.8 - 0.015 * i;
    s.goal = i % 4 == 0 || i < 6;
    s.game = i % 2;
    shots.push_back(s);
  }
  const XgModel m = fit_xg_model(shots);
  ASSERT_EQ(m.lower.size(), 6u);
  EXPECT_DOUBLE_EQ(m.lower[0], 4.0);
  EXPECT_DOUBLE_EQ(m.upper[0], 23.5);
  EXPECT_DOUBLE_EQ(m.upper[2], 2.0);
  std::string error;
  const auto back = parse_xg_model(xg_model_json(m), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, m);
  ShotSample far = shots.back();
  const double at_edge = xg_probability(m, far);
  // Every feature further out than the furthest shot's, which lies on each range's edge.
  far.goal_line_m = 60;  // from near one's own half
  far.alpha = 0.05;
  far.open_angle = 0.02;
  far.goalie_line_m = 30;
  far.goalie_shooter_m = 35;
  EXPECT_DOUBLE_EQ(xg_probability(m, far), at_edge);
  XgModel unheld = m;
  unheld.lower.clear();
  unheld.upper.clear();
  EXPECT_NE(xg_probability(unheld, far), at_edge) << "the test must move the features out of range";
  // A version 2 file without its range, or with a bad one, is an error naming where.
  std::string text = xg_model_json(m);
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("range");
  EXPECT_FALSE(parse_xg_model(j.dump(), &error));
  EXPECT_NE(error.find("/range"), std::string::npos) << error;
  j = nlohmann::json::parse(text);
  j["range"]["upper"][3] = "far";
  EXPECT_FALSE(parse_xg_model(j.dump(), &error));
  EXPECT_NE(error.find("/range/upper/3"), std::string::npos) << error;
  j = nlohmann::json::parse(text);
  j["range"]["lower"][0] = 99.0;
  EXPECT_FALSE(parse_xg_model(j.dump(), &error));
  EXPECT_NE(error.find("/range/lower/0: above upper"), std::string::npos) << error;
  j["version"] = 3;
  EXPECT_FALSE(parse_xg_model(j.dump(), &error));
  EXPECT_NE(error.find("/version"), std::string::npos) << error;
  j["version"] = 4294967298LL;  // 2 in an int's low bits
  EXPECT_FALSE(parse_xg_model(j.dump(), &error));
  EXPECT_NE(error.find("/version"), std::string::npos) << error;
  XgModel half = m;  // a lower edge without an upper one is no range: version 1, and it reads back
  half.upper.clear();
  EXPECT_TRUE(parse_xg_model(xg_model_json(half), &error)) << error;
}

// The xG field's features at a point, by hand: the left side shoots at x = 52.5 from
// (42.5, 0), the goalie on the line to the mouth's centre at (51.5, 0).
TEST(XgField, AShotsFeaturesAtAPointByHand) {
  const FieldGeometry field;
  XgShooter shooter;
  shooter.attacking = Side::Left;
  shooter.opponents = {Vec2(51.5, 0)};
  shooter.goalie = Vec2(51.5, 0);
  const ShotSample s = xg_sample_at(Vec2(42.5, 0), field, shooter);
  EXPECT_DOUBLE_EQ(s.goal_line_m, 10.0);
  EXPECT_NEAR(s.alpha, 2 * std::atan(7.01 / 10), 1e-12);
  EXPECT_EQ(s.xi, 1);  // the goalie stands inside (point, post1, post2)
  EXPECT_NEAR(s.goalie_line_m, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.goalie_shooter_m, 9.0);
  EXPECT_NEAR(s.open_angle, s.alpha - 2 * std::asin(1.2 / 9), 1e-12);  // his shadow lies inside the mouth
  // No goalie: the whole mouth open and "far" goalie distances, as analyse records such a shot.
  shooter.goalie.reset();
  shooter.opponents.clear();
  const ShotSample open = xg_sample_at(Vec2(42.5, 3), field, shooter);
  EXPECT_EQ(open.xi, 0);
  EXPECT_DOUBLE_EQ(open.open_angle, open.alpha);
  EXPECT_DOUBLE_EQ(open.goalie_line_m, std::hypot(10.0, 3.0));
  // The right side attacks x = -52.5.
  shooter.attacking = Side::Right;
  EXPECT_DOUBLE_EQ(xg_sample_at(Vec2(-40, 0), field, shooter).goal_line_m, 12.5);
}

// xg_grid's written-out sum is xg_probability's, clipping of far goalies included.
TEST(XgField, TheGridIsTheModelAtEachCellCentre) {
  XgModel model;
  model.features = feature_names(FeatureSet::Xg);
  model.intercept = -2.7;
  model.coefficients = {0.05, 11.3, -1.1, 0.116, -0.037, -8.5};
  model.lower = {2, 0.1, 0, 0, 1, 0};  // held to a range, as a fitted model is
  model.upper = {30, 2.5, 4, 20, 30, 2};
  const FieldGeometry field;
  const GridSpec spec = pitch_grid(field, 105, 68);
  // Both goals (the posts' order flips the signed angles), with and without a goalie.
  for (const Side side : {Side::Right, Side::Left})
    for (const bool goalie : {true, false}) {
      SCOPED_TRACE(std::string(side == Side::Left ? "left" : "right") + (goalie ? ", goalie" : ", none"));
      const double s = side == Side::Right ? 1 : -1;  // the attacked goal at x = -52.5 s
      XgShooter shooter;
      shooter.attacking = side;
      shooter.opponents = {Vec2(-50 * s, 1), Vec2(-40 * s, -5), Vec2(-30 * s, 10), Vec2(0, 0)};
      if (goalie) shooter.goalie = Vec2(-50 * s, 1);
      Eigen::ArrayXXf grid;
      xg_grid(model, spec, field, shooter, grid);
      ASSERT_EQ(grid.rows(), 68);
      ASSERT_EQ(grid.cols(), 105);
      double max_diff = 0;
      for (int c = 0; c < spec.columns; ++c)
        for (int r = 0; r < spec.rows; ++r) {
          const double want = xg_at(model, Vec2(spec.cell_x(c), spec.cell_y(r)), field, shooter);
          max_diff = std::max(max_diff, std::abs(want - grid(r, c)));
        }
      EXPECT_LE(max_diff, 1e-6);
      // Near the attacked goal is likelier than the halfway line, far from it.
      EXPECT_GT(grid(34, side == Side::Right ? 5 : 99), grid(34, 52));
    }
}

}  // namespace
}  // namespace model
