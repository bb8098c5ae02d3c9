#pragma once
// The fitted expected-goals model of `fieldlens analyse` (issue 16): a logistic regression on
// the shot's features (calibration.h, FeatureSet::Xg), saved as a small JSON file:
//   {"format": "fieldlens-xg", "version": 2, "features": ["d_m", ...],
//    "intercept": b0, "coefficients": [b1, ...], "fitted_on": {"shots": n, "goals": k},
//    "range": {"lower": [...], "upper": [...]}}
// The range is each feature's extent over the shots it was fitted on; a feature outside it is
// taken at its edge, so the model is not extrapolated (a linear logit fitted near goal would
// otherwise rise again far from it). Version 1 files have no range and are read as before.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/calibration.h"

namespace model {

struct XgModel {
  std::vector<std::string> features;  // feature_names(FeatureSet::Xg)
  double intercept = 0;
  std::vector<double> coefficients;   // one per feature
  int shots = 0, goals = 0;           // what it was fitted on
  std::vector<double> lower, upper;   // per feature, the fitted shots' extent (empty: not held)
  bool operator==(const XgModel&) const = default;
};

// Fitted on every sample (no held-out game: this is the model to use on new games).
XgModel fit_xg_model(std::span<const ShotSample> samples);
double xg_probability(const XgModel& model, const ShotSample& sample);
// The logit of features `x` (features_of's order), each held to the model's range.
double xg_logit(const XgModel& model, const double* x, std::size_t count);

std::string xg_model_json(const XgModel& model);  // pretty-printed, ends with '\n'
// The model in `text`, or nothing with `error` set (what is wrong, with the JSON path).
std::optional<XgModel> parse_xg_model(std::string_view text, std::string* error = nullptr);

}  // namespace model
