#pragma once
// The message texts of one agent's consecutive cycles, zlib-compressed together: how the live
// debug store keeps all but its newest cycles (one text a cycle, ~5x smaller than as sent).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace agentlog {

class CycleTextChunk {
 public:
  // `texts` (cycle -> text), in cycle order; an empty map gives an empty chunk.
  static CycleTextChunk seal(const std::map<int, std::string>& texts);

  int first_cycle() const { return first_; }
  int last_cycle() const { return last_; }
  std::size_t cycles() const { return index_.size(); }
  std::size_t stored_bytes() const { return deflated_.size() + index_.size() * sizeof(Entry); }
  bool holds(int cycle) const;
  // Every text again, inflated once (the caller keeps it for the next look-ups).
  std::optional<std::string> inflate() const;
  // Cycle's text in the inflated bytes; nothing when the chunk has no such cycle.
  std::optional<std::string> text_in(const std::string& inflated, int cycle) const;

 private:
  struct Entry {
    int cycle = 0;
    std::uint32_t offset = 0, length = 0;
  };
  int first_ = 0, last_ = -1;
  std::vector<Entry> index_;
  std::string deflated_;
  std::uint32_t raw_size_ = 0;
};

}  // namespace agentlog
