#include "agentlog/cycle_text_chunk.h"

#include <zlib.h>

#include <algorithm>

namespace agentlog {

CycleTextChunk CycleTextChunk::seal(const std::map<int, std::string>& texts) {
  CycleTextChunk chunk;
  if (texts.empty()) return chunk;
  std::string raw;
  for (const auto& [cycle, text] : texts) {
    chunk.index_.push_back({cycle, static_cast<std::uint32_t>(raw.size()), static_cast<std::uint32_t>(text.size())});
    raw += text;
  }
  chunk.first_ = texts.begin()->first;
  chunk.last_ = texts.rbegin()->first;
  chunk.raw_size_ = static_cast<std::uint32_t>(raw.size());
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  chunk.deflated_.resize(size);
  if (compress2(reinterpret_cast<Bytef*>(chunk.deflated_.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK) {
    chunk.deflated_ = std::move(raw);  // cannot happen with a compressBound buffer; keep it plain then
    chunk.raw_size_ = 0;
    return chunk;
  }
  chunk.deflated_.resize(size);
  chunk.deflated_.shrink_to_fit();
  return chunk;
}

bool CycleTextChunk::holds(int cycle) const {
  const auto it = std::lower_bound(index_.begin(), index_.end(), cycle,
                                   [](const Entry& e, int c) { return e.cycle < c; });
  return it != index_.end() && it->cycle == cycle;
}

std::optional<std::string> CycleTextChunk::inflate() const {
  if (raw_size_ == 0) return deflated_;  // kept plain
  std::string raw(raw_size_, '\0');
  uLongf size = raw_size_;
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(deflated_.data()),
                 static_cast<uLong>(deflated_.size())) != Z_OK ||
      size != raw_size_)
    return std::nullopt;
  return raw;
}

std::optional<std::string> CycleTextChunk::text_in(const std::string& inflated, int cycle) const {
  const auto it = std::lower_bound(index_.begin(), index_.end(), cycle,
                                   [](const Entry& e, int c) { return e.cycle < c; });
  if (it == index_.end() || it->cycle != cycle || std::size_t{it->offset} + it->length > inflated.size())
    return std::nullopt;
  return inflated.substr(it->offset, it->length);
}

}  // namespace agentlog
