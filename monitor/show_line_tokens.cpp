#include "monitor/show_line_tokens.h"

#include <bit>
#include <cstring>

#if (defined(__AVX512BW__) || defined(__AVX2__) || defined(__SSE2__)) && !defined(FIELDLENS_NO_SIMD)
#include <immintrin.h>
#endif

namespace monitor {
namespace {

// For each byte value, the positions of its set bits (lowest first), then zeros.
struct BitPositions {
  alignas(8) std::uint8_t of[256][8];
  constexpr BitPositions() : of{} {
    for (int v = 0; v < 256; ++v) {
      int n = 0;
      for (int bit = 0; bit < 8; ++bit)
        if (v >> bit & 1) of[v][n++] = static_cast<std::uint8_t>(bit);
    }
  }
};
[[maybe_unused]] constexpr BitPositions kBitPositions{};

// Appends base + the position of every set bit of `bits` to `out` at `count`; up to 64
// entries past the new count may be overwritten.
inline void append_positions(std::uint64_t bits, int base, std::uint16_t* out, int& count) {
  std::uint16_t* o = out + count;
  count += std::popcount(bits);
#if defined(__AVX512F__) && !defined(FIELDLENS_NO_SIMD)
  // 16 bits at a time: their lanes' positions packed together (vpcompressd), stored as
  // 16-bit values whatever their number.
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int k = 0; k < 4; ++k) {
    const auto m = static_cast<__mmask16>(bits >> (16 * k));
    const __m512i at = _mm512_maskz_compress_epi32(m, _mm512_add_epi32(lanes, _mm512_set1_epi32(base + 16 * k)));
    // (maskz: the plain form trips g++ 12's -Wmaybe-uninitialized on its undefined source)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(o), _mm512_maskz_cvtepi32_epi16(0xFFFF, at));
    o += std::popcount(static_cast<unsigned>(m));
  }
#elif defined(__SSE4_1__) && !defined(FIELDLENS_NO_SIMD)
  // 8 bits at a time: a table holds each byte value's set-bit positions, widened to 16 bits
  // and offset by the byte's place, stored whatever their number.
  for (int k = 0; k < 8; ++k) {
    const auto byte = static_cast<unsigned>(bits >> (8 * k)) & 0xFFu;
    const __m128i positions = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(kBitPositions.of[byte]));
    const __m128i at =
        _mm_add_epi16(_mm_cvtepu8_epi16(positions), _mm_set1_epi16(static_cast<std::int16_t>(base + 8 * k)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(o), at);
    o += std::popcount(byte);
  }
#else
  // The first 8 (and 16) are written whatever their number, which saves a mispredicted
  // loop exit a block.
  const int n = std::popcount(bits);
  for (int i = 0; i < 8; ++i) {
    o[i] = static_cast<std::uint16_t>(base + std::countr_zero(bits));
    bits &= bits - 1;
  }
  if (n <= 8) return;
  for (int i = 8; i < 16; ++i) {
    o[i] = static_cast<std::uint16_t>(base + std::countr_zero(bits));
    bits &= bits - 1;
  }
  for (int i = 16; bits != 0; ++i) {
    o[i] = static_cast<std::uint16_t>(base + std::countr_zero(bits));
    bits &= bits - 1;
  }
#endif
}

}  // namespace

std::uint64_t separator_mask_scalar(const char* p) {
  std::uint64_t m = 0;
  for (int i = 0; i < 64; ++i)
    m |= std::uint64_t{p[i] == ' ' || p[i] == '(' || p[i] == ')'} << i;
  return m;
}

std::uint64_t separator_mask(const char* p) {
#if defined(__AVX512BW__) && !defined(FIELDLENS_NO_SIMD)
  const __m512i v = _mm512_loadu_si512(p);
  return _mm512_cmpeq_epi8_mask(v, _mm512_set1_epi8(' ')) | _mm512_cmpeq_epi8_mask(v, _mm512_set1_epi8('(')) |
         _mm512_cmpeq_epi8_mask(v, _mm512_set1_epi8(')'));
#elif defined(__AVX2__) && !defined(FIELDLENS_NO_SIMD)
  const auto half = [](const char* q) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q));
    const __m256i hit = _mm256_or_si256(
        _mm256_or_si256(_mm256_cmpeq_epi8(v, _mm256_set1_epi8(' ')), _mm256_cmpeq_epi8(v, _mm256_set1_epi8('('))),
        _mm256_cmpeq_epi8(v, _mm256_set1_epi8(')')));
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(_mm256_movemask_epi8(hit)));
  };
  return half(p) | half(p + 32) << 32;
#elif defined(__SSE2__) && !defined(FIELDLENS_NO_SIMD)
  std::uint64_t m = 0;
  for (int k = 0; k < 4; ++k) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * k));
    const __m128i hit = _mm_or_si128(
        _mm_or_si128(_mm_cmpeq_epi8(v, _mm_set1_epi8(' ')), _mm_cmpeq_epi8(v, _mm_set1_epi8('('))),
        _mm_cmpeq_epi8(v, _mm_set1_epi8(')')));
    m |= static_cast<std::uint64_t>(static_cast<std::uint16_t>(_mm_movemask_epi8(hit))) << (16 * k);
  }
  return m;
#else
  return separator_mask_scalar(p);
#endif
}

bool ShowLineTokens::cut(std::string_view line) {
  count_ = 0;
  if (line.size() > kMaxBytes) return false;
  size_ = static_cast<int>(line.size());
  if (size_ > 0) std::memcpy(bytes_, line.data(), line.size());
  // Zeros to the end of the last block and kPadding beyond.
  std::memset(bytes_ + size_, 0, kPadding);
  int ends = 0;
  std::uint64_t carry = 0;  // 1: the previous block ended inside a token
  for (int base = 0; base < size_; base += 64) {
    if (count_ > kMaxTokens) return false;
    std::uint64_t in_token = ~separator_mask(bytes_ + base);
    if (size_ - base < 64) in_token &= (std::uint64_t{1} << (size_ - base)) - 1;
    const std::uint64_t before = in_token << 1 | carry;  // bit i: byte i - 1 is in a token
    append_positions(in_token & ~before, base, begin_, count_);
    append_positions(~in_token & before, base, end_, ends);
    carry = in_token >> 63;
  }
  if (carry) end_[ends++] = static_cast<std::uint16_t>(size_);  // a token up to a 64-byte boundary
  if (count_ > kMaxTokens) return false;
  for (int t = count_; t < count_ + kSlack; ++t) begin_[t] = end_[t] = static_cast<std::uint16_t>(size_);
  return true;
}

}  // namespace monitor
