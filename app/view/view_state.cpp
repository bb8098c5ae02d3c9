#include "app/view/view_state.h"

namespace fieldlens::view {

std::optional<Overlay> overlay_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kOverlayNames.size(); ++i)
    if (kOverlayNames[i] == name) return static_cast<Overlay>(i);
  return std::nullopt;
}

bool overlay_implemented(Overlay overlay) { return overlay != Overlay::Count; }

OverlaySet opening_overlays() {
  OverlaySet set;
  // agent / belief draw nothing until agent logs are opened: on, so opening them shows them.
  for (const Overlay o : {Overlay::Heatmap, Overlay::Arcs, Overlay::Decisions, Overlay::Agent, Overlay::Belief})
    set.set(o, true);
  return set;
}

namespace {

bool same_formation(const model::Formation& a, const model::Formation& b) {
  if (a.name != b.name || a.columns != b.columns || a.rows != b.rows) return false;
  for (std::size_t i = 0; i < a.roles.size(); ++i) {
    const model::FormationRole &p = a.roles[i], &q = b.roles[i];
    if (p.unum != q.unum || p.role != q.role || !(p.zone == q.zone) || p.home != q.home) return false;
  }
  return true;
}

}  // namespace

bool FormationPair::operator==(const FormationPair& other) const {
  return same_formation((*this)[0], other[0]) && same_formation((*this)[1], other[1]);
}

model::ModelParams model_params(const ViewState& view) {
  return view.params;
}

}  // namespace fieldlens::view
