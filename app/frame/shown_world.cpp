#include "app/frame/shown_world.h"

#include <algorithm>

namespace fieldlens::frame {

const model::WorldState& ShownWorld::fetch(const view::ShowSource& source, std::size_t index) {
  if (source.size() == 0) {
    if (cached_index_) recorded_changed_ = true;
    recorded_ = model::WorldState{};
    cached_index_.reset();
    return recorded_;
  }
  index = std::min(index, source.size() - 1);
  if (!cached_index_ || *cached_index_ != index || cached_revision_ != source.revision()) {
    recorded_ = source.world(index);
    cached_index_ = index;
    cached_revision_ = source.revision();
    recorded_changed_ = true;
  }
  return recorded_;
}

const model::WorldState& ShownWorld::apply_what_if(const view::ViewState& view) {
  if (!recorded_changed_ && applied_revision_ == view.what_if.revision()) return world_;
  const model::WhatIfLayer& layer = view.what_if.layer();
  world_ = layer.empty() ? recorded_ : layer.apply(recorded_);
  applied_revision_ = view.what_if.revision();
  recorded_changed_ = false;
  return world_;
}

}  // namespace fieldlens::frame
