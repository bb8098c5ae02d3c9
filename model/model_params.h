#pragma once
// Every tunable of the decision model, with the paper's / model-spec's defaults.
#include <optional>

namespace model {

// The shooter's kicking ability f against the best of the game, f_max (Model 1).
struct KickAbility {
  double f = 1.0;
  double f_max = 1.0;
  bool operator==(const KickAbility&) const = default;
};

struct ModelParams {
  double shoot_threshold = 0.6;         // section 5.1: shoot when S >= 0.6
  double d_unit = 1.0;                  // metres per unit of d (the paper: 1 m)
  bool xi_triangle_rule = true;         // count opponents inside (point, post, post)
  bool xi_press_rule = true;            // count other opponents within press_radius
  double press_radius = 2.0;            // metres
  double trust_threshold = 1.0 / 2500;  // Model 3: 1 / audio_cut_dist^2 (50 m)
  int dribble_directions = 16;
  double dribble_radius = 5.0;          // metres
  double gradient_step = 1.0;           // metres a defender moves along grad D per decision
  std::optional<KickAbility> kick_override;  // replaces every player's f / f_max

  bool operator==(const ModelParams&) const = default;
};

}  // namespace model
