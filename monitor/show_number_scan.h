#pragma once
// The numbers of a show line in the server's log layout, read straight off the text as the
// packed show decoder needs them: naturals (1..7 digits) and decimals [-]I[.F] (1..7 digits
// each). The token's length is known beforehand (show_line_tokens.h found it), so reading one
// number does not wait for the previous one. The caller guarantees 16 readable bytes at `p`
// (the tokens' text is a padded copy), so nothing here checks bounds, and that the byte
// after the token is a separator (not a digit, '-' or '.').
//
// Decimals have a SIMD form (SSE4.1: one 16-byte load, the digits gathered by one shuffle,
// summed by multiply-adds) chosen at compile time, and a scalar form (8 bytes at a time,
// SWAR) for any other target; both give the same result for every input
// (tests/monitor/test_show_number_scan.cpp compares them where the SIMD one is built).
#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE4_1__) && !defined(FIELDLENS_NO_SIMD)
#include <immintrin.h>
#define FIELDLENS_SHOW_NUMBER_SIMD 1
#endif

namespace monitor::show_number {

// A decimal as written: value = mantissa / 10^frac, negated if neg.
struct Decimal {
  std::uint64_t mantissa = 0;
  int frac = 0;
  bool neg = false;
  bool operator==(const Decimal&) const = default;
};

inline std::uint64_t load8(const char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return w;
}

// 0x80 in each byte of `w` that is not '0'..'9' (no carries between bytes).
inline std::uint64_t non_digits(std::uint64_t w) {
  const std::uint64_t t = w ^ 0x3030303030303030ull;
  return (((t & 0x7F7F7F7F7F7F7F7Full) + 0x7676767676767676ull) | t) & 0x8080808080808080ull;
}

// The value of the first n (1..7) digit characters of `w` (first character lowest).
inline std::uint64_t digits_value(std::uint64_t w, int n) {
  std::uint64_t v = (w ^ 0x3030303030303030ull) << (8 * (8 - n));  // leading zeros below
  v = v * 10 + (v >> 8);
  return (((v & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
          (((v >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >> 32;
}

// The `length` bytes at p are 1..7 digits: true, their value in v.
[[gnu::always_inline]] inline bool natural(const char* p, int length, std::uint64_t& v) {
  const std::uint64_t w = load8(p);
  const int n = std::countr_zero(non_digits(w)) >> 3;  // 8: no non-digit in the 8 bytes
  if ((length < 1) | (length > 7) | (n != length)) return false;
  v = digits_value(w, n);
  return true;
}

// The `length` bytes at p are [-]I[.F]: true, the number in d.
[[gnu::always_inline]] inline bool decimal_scalar(const char* p, int length, Decimal& d) {
  const bool neg = *p == '-';
  const char* q = p + neg;
  const std::uint64_t w = load8(q);
  const int n = std::countr_zero(non_digits(w)) >> 3;
  if (n == 0 || n == 8) return false;
  std::uint64_t mantissa = digits_value(w, n);
  int frac = 0;
  if (q[n] == '.') {
    const std::uint64_t f = load8(q + n + 1);
    frac = std::countr_zero(non_digits(f)) >> 3;
    if (frac == 0 || frac == 8) return false;
    constexpr std::uint64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
    mantissa = mantissa * kPow10[frac] + digits_value(f, frac);
  }
  if (neg + n + (frac > 0) + frac != length) return false;
  d.mantissa = mantissa;
  d.frac = frac;
  d.neg = neg;
  return true;
}

#ifdef FIELDLENS_SHOW_NUMBER_SIMD
namespace detail {
// For I digits (1..7) and F digits (0..7): the shuffle that moves them, without the '.',
// to the last I+F lanes of a register (the lanes before them zero).
struct GatherTable {
  alignas(16) std::int8_t lanes[8 * 8][16];
  constexpr GatherTable() : lanes{} {
    for (int i = 0; i < 8; ++i)
      for (int f = 0; f < 8; ++f) {
        std::int8_t* m = lanes[i * 8 + f];
        const int first = 16 - i - f;
        for (int lane = 0; lane < 16; ++lane) {
          const int k = lane - first;  // k-th digit
          m[lane] = k < 0 ? std::int8_t{-128} : static_cast<std::int8_t>(k < i ? k : k + 1);
        }
      }
  }
};
inline constexpr GatherTable kGather{};
}  // namespace detail

[[gnu::always_inline]] inline bool decimal_simd(const char* p, int length, Decimal& d) {
  const bool neg = *p == '-';
  const char* q = p + neg;
  const int rest = length - neg;  // I, or I.F
  const __m128i text = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
  const __m128i values = _mm_sub_epi8(text, _mm_set1_epi8('0'));
  const __m128i is_digit = _mm_cmpeq_epi8(_mm_min_epu8(values, _mm_set1_epi8(9)), values);
  const auto digits = static_cast<unsigned>(_mm_movemask_epi8(is_digit));
  const int n = std::countr_zero(~digits);  // digits has 16 bits: n <= 16
  // Without a '.', the token is I; with one, I '.' F and F all digits.
  const bool has_dot = n < rest;
  const int frac = has_dot ? rest - n - 1 : 0;
  // One test of them all (the forms are data: no branch on them to mispredict).
  if ((rest > 15) | (n == 0) | (n > 7) | (n > rest) | (frac > 7) | (has_dot & ((frac == 0) | (q[n] != '.'))) |
      (((~digits >> (n + 1)) & ((1u << (frac & 15)) - 1)) != 0))
    return false;
  // Right-aligned digits, then pairs, quads, eights: two 8-digit halves.
  const __m128i gathered = _mm_shuffle_epi8(
      values, _mm_load_si128(reinterpret_cast<const __m128i*>(detail::kGather.lanes[n * 8 + frac])));
  const __m128i pairs = _mm_maddubs_epi16(gathered, _mm_set1_epi16(0x010A));  // 10a + b
  const __m128i quads = _mm_madd_epi16(pairs, _mm_set1_epi32(0x00010064));    // 100ab + cd
  const __m128i packed = _mm_packus_epi32(quads, quads);
  const __m128i eights = _mm_madd_epi16(packed, _mm_set1_epi32(0x00012710));  // 10000abcd + efgh
  const auto halves = static_cast<std::uint64_t>(_mm_cvtsi128_si64(eights));
  d.mantissa = (halves & 0xFFFFFFFFu) * 100000000u + (halves >> 32);
  d.frac = frac;
  d.neg = neg;
  return true;
}
#endif

[[gnu::always_inline]] inline bool decimal(const char* p, int length, Decimal& d) {
#ifdef FIELDLENS_SHOW_NUMBER_SIMD
  return decimal_simd(p, length, d);
#else
  return decimal_scalar(p, length, d);
#endif
}

}  // namespace monitor::show_number
