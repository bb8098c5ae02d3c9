#pragma once
// How well a shot probability separates goals (issue 16): rank, scores, reliability, the
// d_unit that fits S best, the best threshold, and logistic baselines fitted with
// leave-one-game-out cross-validation (Newton / IRLS with Eigen's LDLT). Pure functions.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "model/shots.h"

namespace model {

// One shot as the calibration reads it (what the CSV of `fieldlens analyse` holds).
struct ShotSample {
  int game = 0;  // for leave-one-game-out
  bool goal = false;
  double s = 0;            // Shooting_Success at the run's d_unit
  double goal_line_m = 0;  // d in metres
  double alpha = 0;
  double f = 1, f_max = 1;
  int xi = 0;
  double distance_m = 0;  // to the centre of the goal mouth
  double goalie_line_m = 0, goalie_shooter_m = 0, open_angle = 0;
};
ShotSample shot_sample(const Shot& shot, int game);

inline constexpr double kProbabilityClip = 1e-6;  // log loss and Brier clip to (1e-6, 1-1e-6)

// Area under the ROC curve from the ranks alone (ties count one half); NaN without both classes.
double auc(std::span<const double> scores, std::span<const std::uint8_t> goals);
double brier_score(std::span<const double> p, std::span<const std::uint8_t> goals);
double log_loss(std::span<const double> p, std::span<const std::uint8_t> goals);

struct ReliabilityBin {
  double lo = 0, hi = 0;  // S in [lo, hi); the first bin also takes everything below, the last 1
  int n = 0;
  double mean_s = 0, goal_rate = 0;  // 0 when empty
  bool operator==(const ReliabilityBin&) const = default;
};
// Ten bins of half a decade each, 1e-5 .. 1.
std::vector<ReliabilityBin> reliability(std::span<const double> p, std::span<const std::uint8_t> goals);

struct Threshold {
  double threshold = 0;  // predict a goal when S >= threshold
  double tpr_minus_fpr = 0;
};
// The score with the largest TPR - FPR (the highest such score on a tie).
Threshold best_threshold(std::span<const double> scores, std::span<const std::uint8_t> goals);

struct DUnitFit {
  double d_unit = 1;
  double log_loss = 0;
};
// S recomputed from each sample's inputs for d_unit in [0.1, 1000] m: the minimum log loss
// (a log-spaced grid, then a golden-section search around its best point).
DUnitFit fit_d_unit(std::span<const ShotSample> samples);

// Logistic regression by Newton steps: `x` holds one row per shot, no intercept column; the
// result is (intercept, one weight per column). Columns are standardised inside, and `ridge`
// (on the standardised weights) keeps a separable set finite.
Eigen::VectorXd fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge = 1e-6);
double logistic_probability(const Eigen::VectorXd& coefficients, const Eigen::VectorXd& row);

// Each game's shots predicted by a fit on the other games (with one game: by a fit on all).
std::vector<double> leave_one_game_out(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                       std::span<const int> games, double ridge = 1e-6);

enum class FeatureSet { Distance, DistanceAngle, LogS, Xg };
// The Xg set clips both goalie distances here: a goalie further off than this adds nothing.
inline constexpr double kXgFarGoalie = 40;  // metres
const char* feature_set_name(FeatureSet set);  // "distance", "distance_angle", "log_s", "xg"
std::vector<std::string> feature_names(FeatureSet set);
Eigen::VectorXd features_of(const ShotSample& sample, FeatureSet set);
Eigen::MatrixXd feature_matrix(std::span<const ShotSample> samples, FeatureSet set);

struct Scores {
  double auc = 0, log_loss = 0;
};

struct Calibration {
  int shots = 0, goals = 0;
  double auc = 0, brier = 0, log_loss = 0;  // of S itself
  std::vector<ReliabilityBin> reliability;
  DUnitFit fit;
  Threshold threshold;
  std::map<std::string, Scores> baselines;  // by feature_set_name, cross-validated (NaN: < 2 games)
};
// NaN where a figure has no meaning: AUC without both goals and misses, everything of the
// fit without shots, the baselines with fewer than two games that hold shots.
Calibration calibrate(std::span<const ShotSample> samples);

}  // namespace model
