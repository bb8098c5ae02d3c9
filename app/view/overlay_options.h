#pragma once
// How the analysis overlays are drawn (user preferences, saved in the settings), apart from
// which are on (OverlaySet) and the model's parameters (ViewState::params).
#include <vector>

namespace fieldlens::view {

enum class HeatmapField : int {
  ShootingSuccess,  // S for the shooter (the selection, else the ball holder), Model 1
  Defensive,        // D for the side not in possession, to its own goal, Model 2
  Xg,               // "xG (fitted)": the fitted xG model's probability for the same shooter as S
};

struct OverlayOptions {
  HeatmapField heatmap_field = HeatmapField::ShootingSuccess;
  bool log_scale = true;    // S spans several decades
  double opacity = 0.85;    // of the heatmap over the grass
  std::vector<double> contour_levels = {0.01, 0.1};  // the shoot threshold is always drawn too
  double gradient_spacing = 5.0;                     // metres between the gradient grid's arrows
  int trail_length = 50;                             // cycles the trails overlay reaches back
  bool operator==(const OverlayOptions&) const = default;
};

}  // namespace fieldlens::view
