#pragma once
// The xG models the view offers: the bundled one (assets/xg/default.json, fitted on the
// corpus by `fieldlens analyse --save-model`) and one read from a file (--xg-model).
#include <optional>
#include <string>

#include "model/xg_model.h"
#include "app/view/view_state.h"

namespace fieldlens::view {

// Parsed once; null when this build has no bundled model.
const model::XgModel* bundled_xg_model();
// The model of the file at `path`, or nothing with `error` naming the file and what is wrong.
std::optional<model::XgModel> read_xg_model(const std::string& path, std::string& error);
// The model the xG heatmap uses: the view's own, else the bundled one (null: none).
const model::XgModel* xg_model_for(const DrawnView& view);

}  // namespace fieldlens::view
