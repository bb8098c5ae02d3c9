#pragma once
// The world the frame shows: the source's show at the view's index, fetched again only when
// the index or the source's revision changes, with the view's what-if layer applied over it
// only when either side changed. The one place the shown world is made.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "app/view/show_source.h"
#include "app/view/view_state.h"
#include "model/world_state.h"

namespace fieldlens::frame {

class ShownWorld {
 public:
  // The show at `index` (clamped) as the source has it; an empty world for an empty source.
  const model::WorldState& fetch(const view::ShowSource& source, std::size_t index);
  // The fetched show with the view's edits.
  const model::WorldState& apply_what_if(const view::ViewState& view);
  const model::WorldState& world() const { return world_; }
  const model::WorldState& recorded() const { return recorded_; }

 private:
  model::WorldState recorded_;  // the source's show, cached by index and revision
  model::WorldState world_;     // recorded_ with the view's what-if layer applied
  std::optional<std::size_t> cached_index_;
  std::size_t cached_revision_ = 0;
  std::uint64_t applied_revision_ = 0;
  bool recorded_changed_ = true;
};

}  // namespace fieldlens::frame
