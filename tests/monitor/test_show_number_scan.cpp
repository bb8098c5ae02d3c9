// The show decoder's number readers (scalar, and SIMD where this build has it) against a
// plain byte-by-byte reading of the same grammar, on exact values and on many random tokens.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "monitor/show_number_scan.h"

namespace monitor {
namespace {

using show_number::Decimal;

// The token with a separator and zero bytes after it, as the decoder guarantees.
struct Padded {
  char bytes[64] = {};
  int length = 0;
  explicit Padded(const std::string& token, char separator = ' ') {
    length = static_cast<int>(std::min<std::size_t>(token.size(), 40));
    std::memcpy(bytes, token.data(), static_cast<std::size_t>(length));
    bytes[length] = separator;
  }
};

bool all_digits(const char* p, int n) {
  for (int i = 0; i < n; ++i)
    if (p[i] < '0' || p[i] > '9') return false;
  return true;
}

// The grammar read one byte at a time: [-]I[.F], I and F 1..7 digits, the whole token.
bool reference_decimal(const char* p, int length, Decimal& d) {
  const bool neg = length > 0 && *p == '-';
  const char* q = p + neg;
  const int rest = length - neg;
  int n = 0;
  while (n < rest && q[n] != '.') ++n;
  const int frac = n < rest ? rest - n - 1 : 0;
  if (n < 1 || n > 7 || !all_digits(q, n)) return false;
  if (n < rest && (frac < 1 || frac > 7 || !all_digits(q + n + 1, frac))) return false;
  std::uint64_t m = 0;
  for (int i = 0; i < n; ++i) m = m * 10 + static_cast<std::uint64_t>(q[i] - '0');
  for (int i = 0; i < frac; ++i) m = m * 10 + static_cast<std::uint64_t>(q[n + 1 + i] - '0');
  d = Decimal{m, frac, neg};
  return true;
}

bool reference_natural(const char* p, int length, std::uint64_t& v) {
  if (length < 1 || length > 7 || !all_digits(p, length)) return false;
  v = 0;
  for (int i = 0; i < length; ++i) v = v * 10 + static_cast<std::uint64_t>(p[i] - '0');
  return true;
}

// Every reader agrees with the reference on the token; returns the reference's verdict.
bool check_all(const std::string& token, char separator = ' ') {
  const Padded in(token, separator);
  Decimal want{}, got{};
  const bool ok = reference_decimal(in.bytes, in.length, want);
  EXPECT_EQ(show_number::decimal_scalar(in.bytes, in.length, got), ok) << '"' << token << '"';
  if (ok) {
    EXPECT_EQ(got, want) << '"' << token << '"';
  }
#ifdef FIELDLENS_SHOW_NUMBER_SIMD
  got = {};
  EXPECT_EQ(show_number::decimal_simd(in.bytes, in.length, got), ok) << '"' << token << '"';
  if (ok) {
    EXPECT_EQ(got, want) << '"' << token << '"';
  }
#endif
  std::uint64_t v_want = 0, v_got = 0;
  const bool natural = reference_natural(in.bytes, in.length, v_want);
  EXPECT_EQ(show_number::natural(in.bytes, in.length, v_got), natural) << '"' << token << '"';
  if (natural) {
    EXPECT_EQ(v_got, v_want) << '"' << token << '"';
  }
  return ok;
}

TEST(ShowNumberScan, ExactValues) {
  Decimal d;
  const Padded a("-49.1263");
  ASSERT_TRUE(show_number::decimal(a.bytes, a.length, d));
  EXPECT_EQ(d, (Decimal{491263, 4, true}));
  const Padded b("1234567.7654321", ')');
  ASSERT_TRUE(show_number::decimal(b.bytes, b.length, d));
  EXPECT_EQ(d, (Decimal{12345677654321ull, 7, false}));
  const Padded c("-0");
  ASSERT_TRUE(show_number::decimal(c.bytes, c.length, d));
  EXPECT_EQ(d, (Decimal{0, 0, true}));
  for (const char* bad : {"12345678", "1.", ".5", "-", "1.12345678", "", "1e3", "+1", "1.2.3", "--1", "1-"}) {
    const Padded in(bad);
    EXPECT_FALSE(show_number::decimal(in.bytes, in.length, d)) << bad;
  }
  std::uint64_t v = 0;
  const Padded n("130600", ')');
  ASSERT_TRUE(show_number::natural(n.bytes, n.length, v));
  EXPECT_EQ(v, 130600u);
  for (const char* bad : {"12345678", "-1", "", "1.5", "0x1"}) {
    const Padded in(bad);
    EXPECT_FALSE(show_number::natural(in.bytes, in.length, v)) << bad;
  }
}

TEST(ShowNumberScan, EveryReaderAgreesOnRandomTokens) {
  std::mt19937 rng(12345);
  // Token bytes: never a separator (' ', '(' or ')'), as show_line_tokens cuts them.
  const char alphabet[] = "01234567890123456789012345678901234567890123456789.-.x\t";
  int numbers = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string token(1 + rng() % 18, '0');
    for (char& ch : token) ch = alphabet[rng() % (sizeof(alphabet) - 1)];
    if (check_all(token, i % 2 ? ' ' : ')')) ++numbers;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(numbers, 1000);  // the tokens do reach the accepting paths
}

TEST(ShowNumberScan, EveryReaderAgreesOnEveryDigitCount) {
  for (int i = 0; i <= 9; ++i)
    for (int f = -1; f <= 9; ++f)
      for (const char* sign : {"", "-"}) {
        std::string token(sign);
        token.append("9876543210", static_cast<std::size_t>(i));
        if (f >= 0) token.append(".").append("1234567890", static_cast<std::size_t>(f));
        check_all(token);
      }
}

}  // namespace
}  // namespace monitor
