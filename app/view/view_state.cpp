#include "app/view/view_state.h"

namespace fieldlens::view {

std::optional<Overlay> overlay_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kOverlayNames.size(); ++i)
    if (kOverlayNames[i] == name) return static_cast<Overlay>(i);
  return std::nullopt;
}

bool overlay_implemented(Overlay overlay) { return overlay != Overlay::Count; }

model::ModelParams model_params(const ViewState& view) {
  return view.params;
}

}  // namespace fieldlens::view
