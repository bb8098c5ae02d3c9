#pragma once
// One part of a log loaded on several threads: a block of whole lines whose show lines are
// decoded and packed on a helper thread, against the decoder's own dictionaries, while the
// loading thread reads the lines before it. Every other line, and any show the fast decoder
// does not take, is kept as text, so the in-order pass that appends the part to the
// timeline applies it exactly as a serial load would (same shows, same faults).
#include <cstdint>
#include <string_view>
#include <vector>

#include "model/world_state.h"
#include "monitor/compact_show.h"
#include "monitor/show_store.h"

namespace monitor {

class LogBlockDecoder {
 public:
  struct Line {
    std::uint32_t begin = 0, length = 0;  // in the block, without the '\n'
    std::int32_t show = -1;               // index into shows(), or -1: apply the text
    bool own_play_mode = false, own_teams = false;
  };

  // `block` is whole lines, each ending in '\n'. Results replace the previous block's;
  // the dictionaries and their mapping into the timeline carry over.
  void decode(std::string_view block);

  const std::vector<Line>& lines() const { return lines_; }
  const std::vector<detail::PackedShow>& shows() const { return shows_; }
  const detail::ShowStore& dictionaries() const { return dictionaries_; }
  detail::ForeignIndex& index_in_timeline() { return index_in_timeline_; }

 private:
  std::vector<Line> lines_;
  std::vector<detail::PackedShow> shows_;
  detail::ShowStore dictionaries_;
  detail::ForeignIndex index_in_timeline_;
  model::WorldState world_;
};

}  // namespace monitor
