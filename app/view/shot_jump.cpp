#include "app/view/shot_jump.h"

namespace fieldlens::view {

std::optional<std::size_t> shot_show(const ShowSource& source, const ShotJump& jump) {
  const std::size_t size = source.size();
  if (jump.show < size && source.cycle(jump.show) == jump.cycle) return jump.show;
  // Cycles never go down along a timeline: the first show at or after the cycle.
  std::size_t lo = 0, hi = size;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (source.cycle(mid) < jump.cycle) lo = mid + 1;
    else hi = mid;
  }
  if (lo < size && source.cycle(lo) == jump.cycle) return lo;
  return std::nullopt;
}

bool jump_to_shot(ViewState& view, const ShowSource& source, const ShotJump& jump) {
  const std::optional<std::size_t> show = shot_show(source, jump);
  if (!show) return false;
  view.current = *show;
  view.playing = false;
  view.follow_live = false;
  view.selected = jump.shooter;
  view.auto_select = false;
  if (jump.heatmap) view.overlays.set(Overlay::Heatmap, true);
  return true;
}

}  // namespace fieldlens::view
