#pragma once
// The pieces of a log that one helper thread takes in a parallel load (piece_crew.h): whole
// lines whose show lines are decoded and packed against the decoder's own dictionaries,
// while the loading thread reads the lines before them. Every other line, and any show the fast decoder
// does not take, is kept as text, so the in-order pass that appends the part to the
// timeline applies it exactly as a serial load would (same shows, same faults).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "model/world_state.h"
#include "monitor/compact_show.h"
#include "monitor/show_store.h"

namespace monitor {

// Packed shows kept in fixed chunks: growing never moves a record. (A vector doubling from
// 4 to 8 MB, copied into fresh pages, cost a helper thread ~12 ms, a third of a load.)
// clear() keeps the chunks for the next block.
class PackedShowList {
 public:
  const detail::PackedShow& operator[](std::size_t i) const { return (*chunks_[i / kChunk])[i % kChunk]; }
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }
  void push_back(const detail::PackedShow& show) {
    if (size_ == chunks_.size() * kChunk) chunks_.push_back(std::make_unique<Chunk>());
    (*chunks_[size_ / kChunk])[size_ % kChunk] = show;
    ++size_;
  }

 private:
  static constexpr std::size_t kChunk = 64;  // ~60 KB: below malloc's mmap threshold, so reused
  using Chunk = std::array<detail::PackedShow, kChunk>;
  std::vector<std::unique_ptr<Chunk>> chunks_;
  std::size_t size_ = 0;
};

class LogBlockDecoder {
 public:
  struct Line {
    std::uint32_t begin = 0, length = 0;  // in the block, without the '\n'
    std::int32_t show = -1;               // index into shows(), or -1: apply the text
    bool own_play_mode = false, own_teams = false;
  };

  // Pieces of a block in turn, each whole lines ending in '\n': a piece's lines are
  // [first, end) of lines(), their begin offsets relative to that piece. clear() starts
  // the next block; the dictionaries and their mapping into the timeline carry over.
  struct Range {
    std::size_t first = 0, end = 0;
  };
  Range decode_more(std::string_view piece);
  void clear() {
    lines_.clear();
    shows_.clear();
  }

  const std::vector<Line>& lines() const { return lines_; }
  const PackedShowList& shows() const { return shows_; }
  const detail::ShowStore& dictionaries() const { return dictionaries_; }
  detail::ForeignIndex& index_in_timeline() { return index_in_timeline_; }

 private:
  std::vector<Line> lines_;
  PackedShowList shows_;
  detail::ShowStore dictionaries_;
  detail::ForeignIndex index_in_timeline_;
  model::WorldState world_;
};

}  // namespace monitor
