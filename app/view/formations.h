#pragma once
// The formations compiled in from assets/formations/ ("4-3-3", "4-4-2"), parsed in this one
// place, once, and the ones the view's overlays, inspector and decision strip use.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/view/view_state.h"
#include "model/formation.h"
#include "model/result.h"

namespace fieldlens::view {

// By name; an unknown name gives an error listing the known ones.
model::Result<model::Formation> embedded_formation(std::string_view name);
std::vector<std::string> embedded_formation_names();
// The formation both sides get in the decisions overlay and the inspector: the first
// embedded one that parses; none when none does (no decisions then).
const std::optional<model::Formation>& default_formation();
// The scene's (view.formations) or default_formation() for both; null when neither exists.
// Points into `view` or a static: valid while view.formations is not reassigned (no copy a frame).
const std::array<model::Formation, 2>* formations_for(const ViewState& view);

}  // namespace fieldlens::view
