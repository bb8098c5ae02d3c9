#include "model/calibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "model/evaluation.h"

namespace model {

namespace {

double clip(double p) { return std::clamp(p, kProbabilityClip, 1 - kProbabilityClip); }
double sigmoid(double z) { return z >= 0 ? 1 / (1 + std::exp(-z)) : std::exp(z) / (1 + std::exp(z)); }

double s_at(const ShotSample& s, double d_unit) {
  return shooting_success(s.goal_line_m / d_unit, s.alpha, s.f, s.f_max, s.xi);
}

double log_loss_at(std::span<const ShotSample> samples, double d_unit) {
  double sum = 0;
  for (const ShotSample& s : samples) {
    const double p = clip(s_at(s, d_unit));
    sum -= s.goal ? std::log(p) : std::log(1 - p);
  }
  return samples.empty() ? 0 : sum / static_cast<double>(samples.size());
}

}  // namespace

ShotSample shot_sample(const Shot& shot, int game) {
  ShotSample s;
  s.game = game;
  s.goal = shot.outcome == ShotOutcome::Goal;
  s.s = shot.eval.s;
  s.goal_line_m = shot.goal_line_m;
  s.alpha = shot.eval.alpha;
  s.f = shot.eval.kick.f;
  s.f_max = shot.eval.kick.f_max;
  s.xi = shot.eval.interference.xi();
  s.distance_m = shot.goal_distance_m;
  s.goalie_line_m = shot.goalie.to_shot_line;
  s.goalie_shooter_m = shot.goalie.to_shooter;
  s.open_angle = shot.goalie.open_angle;
  return s;
}

double auc(std::span<const double> scores, std::span<const std::uint8_t> goals) {
  const std::size_t n = std::min(scores.size(), goals.size());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  double positive_ranks = 0;
  std::size_t positives = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) ++j;
    const double rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;  // 1-based mean rank
    for (std::size_t k = i; k < j; ++k)
      if (goals[order[k]]) positive_ranks += rank, ++positives;
    i = j;
  }
  const std::size_t negatives = n - positives;
  if (positives == 0 || negatives == 0) return std::numeric_limits<double>::quiet_NaN();
  const double p = static_cast<double>(positives);
  return (positive_ranks - p * (p + 1) / 2) / (p * static_cast<double>(negatives));
}

double brier_score(std::span<const double> p, std::span<const std::uint8_t> goals) {
  const std::size_t n = std::min(p.size(), goals.size());
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = clip(p[i]) - (goals[i] ? 1.0 : 0.0);
    sum += e * e;
  }
  return n ? sum / static_cast<double>(n) : 0;
}

double log_loss(std::span<const double> p, std::span<const std::uint8_t> goals) {
  const std::size_t n = std::min(p.size(), goals.size());
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum -= goals[i] ? std::log(clip(p[i])) : std::log(1 - clip(p[i]));
  return n ? sum / static_cast<double>(n) : 0;
}

std::vector<ReliabilityBin> reliability(std::span<const double> p, std::span<const std::uint8_t> goals) {
  constexpr int kBins = 10;
  std::vector<ReliabilityBin> bins(kBins);
  std::vector<double> goal_count(kBins, 0);
  for (int b = 0; b < kBins; ++b) {
    bins[b].lo = std::pow(10.0, -5 + 0.5 * b);
    bins[b].hi = std::pow(10.0, -5 + 0.5 * (b + 1));
  }
  const std::size_t n = std::min(p.size(), goals.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double v = p[i];
    const int b = v > 0 ? std::clamp(static_cast<int>(std::floor((std::log10(v) + 5) / 0.5)), 0, kBins - 1) : 0;
    ++bins[b].n;
    bins[b].mean_s += v;
    goal_count[b] += goals[i] ? 1 : 0;
  }
  for (int b = 0; b < kBins; ++b) {
    if (bins[b].n == 0) continue;
    bins[b].mean_s /= bins[b].n;
    bins[b].goal_rate = goal_count[b] / bins[b].n;
  }
  return bins;
}

Threshold best_threshold(std::span<const double> scores, std::span<const std::uint8_t> goals) {
  const std::size_t n = std::min(scores.size(), goals.size());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
  double positives = 0;
  for (std::size_t i = 0; i < n; ++i) positives += goals[i] ? 1 : 0;
  const double negatives = static_cast<double>(n) - positives;
  Threshold best;
  best.tpr_minus_fpr = -std::numeric_limits<double>::infinity();
  double tp = 0, fp = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && scores[order[j]] == scores[order[i]]) (goals[order[j]] ? tp : fp) += 1, ++j;
    const double j_stat = (positives ? tp / positives : 0) - (negatives ? fp / negatives : 0);
    if (j_stat > best.tpr_minus_fpr) best = {scores[order[i]], j_stat};
    i = j;
  }
  if (n == 0) best = {};
  return best;
}

DUnitFit fit_d_unit(std::span<const ShotSample> samples) {
  constexpr double kLo = -1, kHi = 3, kStep = 0.02;  // log10 of metres
  double best_e = 0, best_loss = std::numeric_limits<double>::infinity();
  for (double e = kLo; e <= kHi + 1e-9; e += kStep) {
    const double loss = log_loss_at(samples, std::pow(10.0, e));
    if (loss < best_loss) best_loss = loss, best_e = e;
  }
  double a = std::max(kLo, best_e - kStep), b = std::min(kHi, best_e + kStep);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = log_loss_at(samples, std::pow(10.0, c)), fd = log_loss_at(samples, std::pow(10.0, d));
  for (int i = 0; i < 60; ++i) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = log_loss_at(samples, std::pow(10.0, c));
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = log_loss_at(samples, std::pow(10.0, d));
  }
  const double e = (a + b) / 2, loss = log_loss_at(samples, std::pow(10.0, e));
  if (loss <= best_loss) return {std::pow(10.0, e), loss};
  return {std::pow(10.0, best_e), best_loss};
}

Eigen::VectorXd fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge) {
  const Eigen::Index n = x.rows(), k = x.cols();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(k), scale = Eigen::VectorXd::Ones(k);
  if (n > 0) {
    mean = x.colwise().mean().transpose();
    for (Eigen::Index j = 0; j < k; ++j) {
      const double sd = std::sqrt((x.col(j).array() - mean(j)).square().mean());
      scale(j) = sd > 1e-12 ? sd : 1;
    }
  }
  Eigen::MatrixXd z(n, k + 1);
  z.col(0).setOnes();
  for (Eigen::Index j = 0; j < k; ++j) z.col(j + 1) = (x.col(j).array() - mean(j)) / scale(j);
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(k + 1);
  const double rate = n ? std::clamp(y.mean(), 1e-3, 1 - 1e-3) : 0.5;
  beta(0) = std::log(rate / (1 - rate));
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(k + 1, ridge);
  penalty(0) = 0;
  for (int iteration = 0; iteration < 100 && n > 0; ++iteration) {
    const Eigen::VectorXd p = (z * beta).unaryExpr([](double v) { return sigmoid(v); });
    const Eigen::VectorXd w = (p.array() * (1 - p.array())).max(1e-12);
    const Eigen::VectorXd gradient = z.transpose() * (y - p) - penalty.cwiseProduct(beta);
    Eigen::MatrixXd hessian = z.transpose() * w.asDiagonal() * z;
    hessian.diagonal() += penalty + Eigen::VectorXd::Constant(k + 1, 1e-12);
    const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
    if (!step.allFinite()) break;
    beta += step;
    if (step.norm() < 1e-10) break;
  }
  Eigen::VectorXd out(k + 1);
  out(0) = beta(0);
  for (Eigen::Index j = 0; j < k; ++j) {
    out(j + 1) = beta(j + 1) / scale(j);
    out(0) -= out(j + 1) * mean(j);
  }
  return out;
}

double logistic_probability(const Eigen::VectorXd& c, const Eigen::VectorXd& row) {
  return sigmoid(c(0) + c.tail(c.size() - 1).dot(row));
}

std::vector<double> leave_one_game_out(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, std::span<const int> games,
                                       double ridge) {
  const Eigen::Index n = x.rows();
  std::vector<int> ids(games.begin(), games.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<double> p(static_cast<std::size_t>(n), 0.5);
  for (const int held_out : ids) {
    std::vector<Eigen::Index> train, test;
    for (Eigen::Index i = 0; i < n; ++i) (games[i] == held_out ? test : train).push_back(i);
    if (ids.size() == 1) train = test;
    const Eigen::VectorXd c = fit_logistic(x(train, Eigen::all), y(train), ridge);
    for (const Eigen::Index i : test) p[i] = logistic_probability(c, x.row(i).transpose());
  }
  return p;
}

const char* feature_set_name(FeatureSet set) {
  switch (set) {
    case FeatureSet::Distance: return "distance";
    case FeatureSet::DistanceAngle: return "distance_angle";
    case FeatureSet::LogS: return "log_s";
    case FeatureSet::Xg: return "xg";
  }
  return "";
}

std::vector<std::string> feature_names(FeatureSet set) {
  switch (set) {
    case FeatureSet::Distance: return {"distance_m"};
    case FeatureSet::DistanceAngle: return {"distance_m", "alpha"};
    case FeatureSet::LogS: return {"log_s"};
    case FeatureSet::Xg: return {"d_m", "alpha", "xi", "goalie_line_m", "goalie_shooter_m", "open_angle"};
  }
  return {};
}

Eigen::VectorXd features_of(const ShotSample& s, FeatureSet set) {
  switch (set) {
    case FeatureSet::Distance: return Eigen::VectorXd::Constant(1, s.distance_m);
    case FeatureSet::DistanceAngle: return Eigen::Vector2d(s.distance_m, s.alpha);
    case FeatureSet::LogS: return Eigen::VectorXd::Constant(1, std::log(clip(s.s)));
    case FeatureSet::Xg: {
      Eigen::VectorXd v(6);
      v << s.goal_line_m, s.alpha, s.xi, std::min(s.goalie_line_m, kXgFarGoalie), std::min(s.goalie_shooter_m, kXgFarGoalie),
          s.open_angle;
      return v;
    }
  }
  return {};
}

Eigen::MatrixXd feature_matrix(std::span<const ShotSample> samples, FeatureSet set) {
  const Eigen::Index k = features_of(ShotSample{}, set).size();
  Eigen::MatrixXd x(static_cast<Eigen::Index>(samples.size()), k);
  for (std::size_t i = 0; i < samples.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = features_of(samples[i], set);
  return x;
}

Calibration calibrate(std::span<const ShotSample> samples) {
  Calibration c;
  std::vector<double> s;
  std::vector<std::uint8_t> goals;
  std::vector<int> games;
  Eigen::VectorXd y(static_cast<Eigen::Index>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    s.push_back(samples[i].s);
    goals.push_back(samples[i].goal ? 1 : 0);
    games.push_back(samples[i].game);
    y(static_cast<Eigen::Index>(i)) = samples[i].goal ? 1 : 0;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.shots = static_cast<int>(samples.size());
  c.goals = static_cast<int>(std::count(goals.begin(), goals.end(), 1));
  c.auc = auc(s, goals);
  c.reliability = reliability(s, goals);
  if (samples.empty()) {
    c.brier = c.log_loss = nan;
    c.fit = {nan, nan};
    c.threshold = {nan, nan};
  } else {
    c.brier = brier_score(s, goals);
    c.log_loss = log_loss(s, goals);
    c.fit = fit_d_unit(samples);
    c.threshold = best_threshold(s, goals);
  }
  // Cross-validation needs a game to hold out and another to fit on: with fewer, no figure
  // (an in-sample fit would flatter the baselines).
  std::vector<int> ids = games;
  std::sort(ids.begin(), ids.end());
  const bool cross = std::unique(ids.begin(), ids.end()) - ids.begin() >= 2;
  for (const FeatureSet set : {FeatureSet::Distance, FeatureSet::DistanceAngle, FeatureSet::LogS, FeatureSet::Xg}) {
    if (!cross) {
      c.baselines[feature_set_name(set)] = {nan, nan};
      continue;
    }
    const std::vector<double> p = leave_one_game_out(feature_matrix(samples, set), y, games);
    c.baselines[feature_set_name(set)] = {auc(p, goals), log_loss(p, goals)};
  }
  return c;
}

}  // namespace model
