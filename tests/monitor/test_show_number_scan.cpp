// The show decoder's number readers (scalar, and SIMD where this build has it) against a
// plain byte-by-byte reading of the same grammar, on exact values and on many random texts.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "monitor/show_number_scan.h"

namespace monitor {
namespace {

using show_number::Decimal;

// The text with 16 zero bytes after it, as the decoder guarantees.
struct Padded {
  char bytes[64] = {};
  explicit Padded(const std::string& s) { std::memcpy(bytes, s.data(), std::min<std::size_t>(s.size(), 40)); }
};

int digit_run(const char* p) {
  int n = 0;
  while (p[n] >= '0' && p[n] <= '9') ++n;
  return n;
}

// The grammar read one byte at a time: [-]I[.F], I and F 1..7 digits, then ' ' or ')'.
int reference_decimal(const char* p, Decimal& d) {
  const bool neg = *p == '-';
  const char* q = p + neg;
  const int n = digit_run(q);
  if (n < 1 || n > 7) return 0;
  std::uint64_t m = 0;
  for (int i = 0; i < n; ++i) m = m * 10 + static_cast<std::uint64_t>(q[i] - '0');
  q += n;
  int frac = 0;
  if (*q == '.') {
    ++q;
    frac = digit_run(q);
    if (frac < 1 || frac > 7) return 0;
    for (int i = 0; i < frac; ++i) m = m * 10 + static_cast<std::uint64_t>(q[i] - '0');
    q += frac;
  }
  if (*q != ' ' && *q != ')') return 0;
  d = Decimal{m, frac, neg};
  return static_cast<int>(q - p);
}

int reference_natural(const char* p, std::uint64_t& v) {
  const int n = digit_run(p);
  if (n < 1 || n > 7 || (p[n] != ' ' && p[n] != ')')) return 0;
  v = 0;
  for (int i = 0; i < n; ++i) v = v * 10 + static_cast<std::uint64_t>(p[i] - '0');
  return n;
}

// Every reader agrees with the reference on `text`; returns the reference's length.
int check_all(const std::string& text) {
  const Padded in(text);
  Decimal want{}, got{};
  const int n = reference_decimal(in.bytes, want);
  EXPECT_EQ(show_number::decimal_scalar(in.bytes, got), n) << '"' << text << '"';
  if (n > 0) {
    EXPECT_EQ(got, want) << '"' << text << '"';
  }
#ifdef FIELDLENS_SHOW_NUMBER_SIMD
  got = {};
  EXPECT_EQ(show_number::decimal_simd(in.bytes, got), n) << '"' << text << '"';
  if (n > 0) {
    EXPECT_EQ(got, want) << '"' << text << '"';
  }
#endif
  std::uint64_t v_want = 0, v_got = 0;
  const int k = reference_natural(in.bytes, v_want);
  EXPECT_EQ(show_number::natural(in.bytes, v_got), k) << '"' << text << '"';
  if (k > 0) {
    EXPECT_EQ(v_got, v_want) << '"' << text << '"';
  }
  return n;
}

TEST(ShowNumberScan, ExactValues) {
  Decimal d;
  const Padded a("-49.1263 ");
  ASSERT_EQ(show_number::decimal(a.bytes, d), 8);
  EXPECT_EQ(d, (Decimal{491263, 4, true}));
  const Padded b("1234567.7654321)");
  ASSERT_EQ(show_number::decimal(b.bytes, d), 15);
  EXPECT_EQ(d, (Decimal{12345677654321ull, 7, false}));
  const Padded c("-0 ");
  ASSERT_EQ(show_number::decimal(c.bytes, d), 2);
  EXPECT_EQ(d, (Decimal{0, 0, true}));
  for (const char* bad : {"12345678 ", "1. ", ".5 ", "- ", "1.12345678 ", "12", "1e3 ", "+1 ", "1.2.3 ", "--1 "})
    EXPECT_EQ(show_number::decimal(Padded(bad).bytes, d), 0) << bad;
  std::uint64_t v = 0;
  ASSERT_EQ(show_number::natural(Padded("130600)").bytes, v), 6);
  EXPECT_EQ(v, 130600u);
  EXPECT_EQ(show_number::natural(Padded("12345678 ").bytes, v), 0);
  EXPECT_EQ(show_number::natural(Padded("-1 ").bytes, v), 0);
}

TEST(ShowNumberScan, EveryReaderAgreesOnRandomTexts) {
  std::mt19937 rng(12345);
  const char alphabet[] = "0123456789012345678901234567890123456789.-. )x\0";
  int numbers = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string text(1 + rng() % 20, ' ');
    for (char& ch : text) ch = alphabet[rng() % (sizeof(alphabet) - 1)];
    if (check_all(text) > 0) ++numbers;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(numbers, 1000);  // the texts do reach the accepting paths
}

TEST(ShowNumberScan, EveryReaderAgreesOnEveryDigitCount) {
  for (int i = 0; i <= 9; ++i)
    for (int f = -1; f <= 9; ++f)
      for (const char* sign : {"", "-"})
        for (const char* end : {" ", ")", "x", ""}) {
          std::string text(sign);
          text.append("9876543210", static_cast<std::size_t>(i));
          if (f >= 0) text.append(".").append("1234567890", static_cast<std::size_t>(f));
          check_all(text.append(end));
        }
}

}  // namespace
}  // namespace monitor
