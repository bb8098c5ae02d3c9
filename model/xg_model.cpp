#include "model/xg_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace model {

XgModel fit_xg_model(std::span<const ShotSample> samples) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(samples.size()));
  XgModel m;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    y(static_cast<Eigen::Index>(i)) = samples[i].goal ? 1 : 0;
    m.goals += samples[i].goal ? 1 : 0;
  }
  const Eigen::VectorXd c = fit_logistic(feature_matrix(samples, FeatureSet::Xg), y);
  m.features = feature_names(FeatureSet::Xg);
  m.intercept = c(0);
  m.coefficients.assign(c.data() + 1, c.data() + c.size());
  m.shots = static_cast<int>(samples.size());
  // Each feature's extent, in a plain loop (GCC 12 warns falsely inside Eigen's AVX-512 reductions).
  for (const ShotSample& sample : samples) {
    const Eigen::VectorXd x = features_of(sample, FeatureSet::Xg);
    if (m.lower.empty()) m.lower = m.upper = std::vector<double>(x.data(), x.data() + x.size());
    for (std::size_t i = 0; i < m.lower.size(); ++i) {
      m.lower[i] = std::min(m.lower[i], x(static_cast<Eigen::Index>(i)));
      m.upper[i] = std::max(m.upper[i], x(static_cast<Eigen::Index>(i)));
    }
  }
  return m;
}

double xg_logit(const XgModel& model, const double* x, std::size_t count) {
  const bool held = model.lower.size() == model.coefficients.size() && model.upper.size() == model.coefficients.size();
  double z = model.intercept;
  for (std::size_t i = 0; i < model.coefficients.size() && i < count; ++i)
    z += model.coefficients[i] * (held ? std::clamp(x[i], model.lower[i], model.upper[i]) : x[i]);
  return z;
}

double xg_probability(const XgModel& model, const ShotSample& sample) {
  const Eigen::VectorXd x = features_of(sample, FeatureSet::Xg);
  return 1 / (1 + std::exp(-xg_logit(model, x.data(), static_cast<std::size_t>(x.size()))));
}

std::string xg_model_json(const XgModel& m) {
  nlohmann::json j;
  j["format"] = "fieldlens-xg";
  const bool range = m.lower.size() == m.coefficients.size() && m.upper.size() == m.coefficients.size();
  j["version"] = range ? 2 : 1;
  j["features"] = m.features;
  j["intercept"] = m.intercept;
  j["coefficients"] = m.coefficients;
  j["fitted_on"] = {{"shots", m.shots}, {"goals", m.goals}};
  if (range) j["range"] = {{"lower", m.lower}, {"upper", m.upper}};
  return j.dump(2) + "\n";
}

std::optional<XgModel> parse_xg_model(std::string_view text, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<XgModel> {
    if (error) *error = why;
    return std::nullopt;
  };
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("not a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != "fieldlens-xg")
    return fail("/format: not \"fieldlens-xg\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<std::int64_t>() < 1 ||
      j["version"].get<std::int64_t>() > 2)
    return fail("/version: only versions 1 and 2 are known");
  const auto version = j["version"].get<std::int64_t>();
  const std::vector<std::string> want = feature_names(FeatureSet::Xg);
  if (!j.contains("features") || !j["features"].is_array()) return fail("/features: missing");
  XgModel m;
  for (std::size_t i = 0; i < j["features"].size(); ++i) {
    if (!j["features"][i].is_string()) return fail("/features/" + std::to_string(i) + ": not a string");
    m.features.push_back(j["features"][i].get<std::string>());
  }
  if (m.features != want) return fail("/features: expected d_m, alpha, xi, goalie_line_m, goalie_shooter_m, open_angle");
  if (!j.contains("intercept") || !j["intercept"].is_number()) return fail("/intercept: not a number");
  m.intercept = j["intercept"].get<double>();
  if (!j.contains("coefficients") || !j["coefficients"].is_array() || j["coefficients"].size() != want.size())
    return fail("/coefficients: expected " + std::to_string(want.size()) + " numbers");
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (!j["coefficients"][i].is_number()) return fail("/coefficients/" + std::to_string(i) + ": not a number");
    m.coefficients.push_back(j["coefficients"][i].get<double>());
  }
  if (!std::isfinite(m.intercept)) return fail("/intercept: not finite");
  for (std::size_t i = 0; i < m.coefficients.size(); ++i)
    if (!std::isfinite(m.coefficients[i])) return fail("/coefficients/" + std::to_string(i) + ": not finite");
  if (j.contains("fitted_on") && j["fitted_on"].is_object()) {
    const auto& f = j["fitted_on"];
    if (f.contains("shots") && f["shots"].is_number_integer()) m.shots = f["shots"].get<int>();
    if (f.contains("goals") && f["goals"].is_number_integer()) m.goals = f["goals"].get<int>();
  }
  if (version >= 2) {
    if (!j.contains("range") || !j["range"].is_object()) return fail("/range: missing (version 2)");
    for (const char* edge : {"lower", "upper"}) {
      const auto& r = j["range"];
      const std::string at = std::string("/range/") + edge;
      if (!r.contains(edge) || !r[edge].is_array() || r[edge].size() != want.size())
        return fail(at + ": expected " + std::to_string(want.size()) + " numbers");
      std::vector<double>& out = edge[0] == 'l' ? m.lower : m.upper;
      for (std::size_t i = 0; i < want.size(); ++i) {
        if (!r[edge][i].is_number() || !std::isfinite(r[edge][i].get<double>()))
          return fail(at + "/" + std::to_string(i) + ": not a finite number");
        out.push_back(r[edge][i].get<double>());
      }
    }
    for (std::size_t i = 0; i < want.size(); ++i)
      if (m.lower[i] > m.upper[i]) return fail("/range/lower/" + std::to_string(i) + ": above upper");
  }
  return m;
}

}  // namespace model
