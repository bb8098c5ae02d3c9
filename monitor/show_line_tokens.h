#pragma once
// A show line cut into tokens at its separators (' ', '(', ')') in one pass over 64-byte
// blocks: each block's separators as a bit mask (AVX-512BW, AVX2 or SSE2 compares, chosen at
// compile time; a byte loop on other targets), the tokens' starts read off the masks (16 at a
// time by AVX-512's compress where built), and so are their ends.
// The packed show decoder then reads each token at a known place, so its many small numbers
// are decoded side by side instead of each waiting for the previous one's length.
#include <cstdint>
#include <string_view>

namespace monitor {

// Bit i set where p[i] is ' ', '(' or ')' (64 bytes at p).
std::uint64_t separator_mask(const char* p);
std::uint64_t separator_mask_scalar(const char* p);  // the same, a byte at a time

class ShowLineTokens {
 public:
  static constexpr std::size_t kMaxBytes = 16384;  // a log show line is ~3.5 KB
  static constexpr int kMaxTokens = 2048;          // and ~630 tokens
  // Past count(), this many entries read as empty tokens at the end of the line.
  static constexpr int kSlack = 64;
  static constexpr std::size_t kPadding = 64;  // zero bytes readable after the text

  // Copies the line and finds its tokens; false when it is longer than kMaxBytes or has
  // more than kMaxTokens tokens.
  bool cut(std::string_view line);

  int count() const { return count_; }
  int size() const { return size_; }           // of the line, in bytes
  const char* text() const { return bytes_; }  // the copy: kPadding zero bytes follow it
  // Token t is text()[begin(t)] .. text()[end(t) - 1]; for t in [count, count + kSlack):
  // begin == end == size().
  int begin(int t) const { return begin_[t]; }
  int end(int t) const { return end_[t]; }

 private:
  alignas(64) char bytes_[kMaxBytes + kPadding];
  std::uint16_t begin_[kMaxTokens + kSlack + 64];  // + 64: a block's positions are written in bulk
  std::uint16_t end_[kMaxTokens + kSlack + 64];
  int count_ = 0, size_ = 0;
};

}  // namespace monitor
