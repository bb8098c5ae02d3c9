#include "app/frame/trail_cache.h"

namespace fieldlens::frame {

const view::Trails& TrailCache::get(const view::ShowSource& source, const view::ViewState& view) {
  const Key key{&source, source.revision(), view.current, view.overlay_options.trail_length, view.selected};
  if (key_ != key) {
    trails_ = view::trails(source, view.current, view.overlay_options.trail_length, view.selected);
    key_ = key;
  }
  return trails_;
}

}  // namespace fieldlens::frame
