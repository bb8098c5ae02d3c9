#include "monitor/log_block_decoder.h"

#include <array>
#include <cstring>

#include "monitor/fast_show.h"
#include "monitor/packed_show_decoder.h"

namespace monitor {

LogBlockDecoder::Range LogBlockDecoder::decode_more(std::string_view block) {
  const std::size_t first = lines_.size();
  // Placeholders: a show without (pm ..) / (tm ..) takes the timeline's at append time.
  const std::array<model::Team, 2> no_teams{};
  const char* const base = block.data();
  std::size_t at = 0;
  while (at < block.size()) {
    const void* hit = std::memchr(base + at, '\n', block.size() - at);
    const std::size_t end = hit ? static_cast<std::size_t>(static_cast<const char*>(hit) - base) : block.size();
    Line line;
    line.begin = static_cast<std::uint32_t>(at);
    line.length = static_cast<std::uint32_t>(end - at);
    const std::string_view text(base + at, line.length);
    if (text.starts_with("(show ")) {
      bool had_pm = false, had_tm = false;
      detail::PackedShow rec{};
      if (decode_log_show_packed(text, dictionaries_, rec)) {
        line.show = static_cast<std::int32_t>(shows_.size());  // no (pm ..) / (tm ..) in this form
        shows_.push_back(rec);
      } else if (fast_decode_show(text, world_, model::PlayMode::Null, no_teams, had_pm, had_tm)) {
        rec = detail::PackedShow{};  // the packed decoder may have filled some of it
        rec.cycle = world_.cycle;
        if (dictionaries_.pack(world_, rec)) {
          line.show = static_cast<std::int32_t>(shows_.size());
          line.own_play_mode = had_pm;
          line.own_teams = had_tm;
          shows_.push_back(rec);
        }
      }
    }
    lines_.push_back(line);
    at = end + 1;
  }
  return {first, lines_.size()};
}

}  // namespace monitor
