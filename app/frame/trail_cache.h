#pragma once
// The trails overlay's points, read from the source again only when what they depend on
// changed (the show, the length, the selection, the source's contents), not every frame.
#include <cstddef>
#include <optional>

#include "app/view/trails.h"
#include "app/view/view_state.h"

namespace fieldlens::frame {

class TrailCache {
 public:
  const view::Trails& get(const view::ShowSource& source, const view::ViewState& view);

 private:
  struct Key {
    const view::ShowSource* source = nullptr;
    std::size_t revision = 0, current = 0;
    int length = 0;
    std::optional<model::PlayerRef> selected;
    bool operator==(const Key&) const = default;
  };
  std::optional<Key> key_;
  view::Trails trails_;
};

}  // namespace fieldlens::frame
