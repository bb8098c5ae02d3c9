#include "monitor/sexpr.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace monitor::sexpr {
namespace {

// Character classes by table: the tokenizer's inner loops test one byte per load.
enum : std::uint8_t { kSpace = 1, kDelimiter = 2 };
constexpr std::array<std::uint8_t, 256> make_classes() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned char c : {' ', '\t', '\n', '\r', '\0', '\f', '\v'}) t[c] = kSpace | kDelimiter;
  for (unsigned char c : {'(', ')', '"'}) t[c] = kDelimiter;
  return t;
}
constexpr std::array<std::uint8_t, 256> kClass = make_classes();
inline bool is_space(char c) { return kClass[static_cast<unsigned char>(c)] & kSpace; }
inline bool is_delimiter(char c) { return kClass[static_cast<unsigned char>(c)] & kDelimiter; }

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                             1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                             1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

}  // namespace

Token Reader::fail(std::string_view why, std::size_t at) {
  error_ = why;
  error_offset_ = at;
  pos_ = text_.size();
  return {TokenKind::Error, {}, at};
}

Token Reader::peek() {
  if (!has_peek_) {
    peeked_ = next();
    has_peek_ = true;
  }
  return peeked_;
}

Token Reader::next() {
  if (has_peek_) {
    has_peek_ = false;
    return peeked_;
  }
  if (!error_.empty()) return {TokenKind::Error, {}, error_offset_};
  const char* data = text_.data();
  const std::size_t n = text_.size();
  std::size_t i = pos_;
  while (i < n && is_space(data[i])) ++i;
  if (i >= n) {
    pos_ = n;
    if (depth_ != 0) return fail("unbalanced parentheses: input ends inside a list", n);
    return {TokenKind::End, {}, n};
  }
  const char c = data[i];
  if (c == '(') {
    if (depth_ >= max_depth_) return fail("nesting too deep", i);
    ++depth_;
    pos_ = i + 1;
    return {TokenKind::Open, text_.substr(i, 1), i};
  }
  if (c == ')') {
    if (depth_ == 0) return fail("unbalanced parentheses: ')' without '('", i);
    --depth_;
    pos_ = i + 1;
    return {TokenKind::Close, text_.substr(i, 1), i};
  }
  if (c == '"') {
    std::size_t j = i + 1;
    while (j < n && data[j] != '"') ++j;
    if (j >= n) return fail("unterminated string", i);
    pos_ = j + 1;
    return {TokenKind::String, text_.substr(i + 1, j - i - 1), i};
  }
  std::size_t j = i + 1;
  while (j < n && !is_delimiter(data[j])) ++j;
  pos_ = j;
  return {TokenKind::Atom, text_.substr(i, j - i), i};
}

bool Reader::skip_list() {
  const int target = depth_ - 1;
  if (target < 0) return false;
  while (true) {
    const Token t = next();
    if (t.kind == TokenKind::End || t.kind == TokenKind::Error) return false;
    if (t.kind == TokenKind::Close && depth_ == target) return true;
  }
}

std::optional<std::string_view> Reader::rest_as_unescaped_text() {
  if (has_peek_) {
    // Only valid when nothing was peeked past the quote.
    if (peeked_.kind != TokenKind::String) return std::nullopt;
    pos_ = peeked_.offset;
    has_peek_ = false;
  }
  std::size_t i = pos_;
  while (i < text_.size() && is_space(text_[i])) ++i;
  if (i >= text_.size() || text_[i] != '"') return std::nullopt;
  // The closing quote: the last one followed only by ')' and spaces.
  std::size_t j = text_.size();
  while (j > i + 1) {
    const char c = text_[j - 1];
    if (c == ')' || is_space(c)) {
      --j;
      continue;
    }
    break;
  }
  if (j <= i + 1 || text_[j - 1] != '"') return std::nullopt;
  const std::size_t close = j - 1;
  pos_ = close + 1;
  return text_.substr(i + 1, close - i - 1);
}

std::optional<double> parse_double(std::string_view s) {
  const char* p = s.data();
  const char* const end = p + s.size();
  if (p == end) return std::nullopt;
  // Fast path (Clinger): up to 15 significant digits and |exp10| <= 22 give an exact
  // integer mantissa and power of ten, so one multiply/divide is correctly rounded.
  bool negative = false;
  const char* q = p;
  if (*q == '-') {
    negative = true;
    ++q;
  } else if (*q == '+') {
    ++q;
  }
  std::uint64_t mantissa = 0;
  int digits = 0;
  int exp10 = 0;
  bool any = false;
  while (q != end && static_cast<unsigned>(*q - '0') < 10) {
    if (digits < 18) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
      if (mantissa != 0) ++digits;
    } else {
      ++exp10;
      digits = 99;
    }
    any = true;
    ++q;
  }
  if (q != end && *q == '.') {
    ++q;
    while (q != end && static_cast<unsigned>(*q - '0') < 10) {
      if (digits < 18) {
        mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
        if (mantissa != 0) ++digits;
        --exp10;
      } else {
        digits = 99;
      }
      any = true;
      ++q;
    }
  }
  if (!any) return std::nullopt;
  if (q != end && (*q == 'e' || *q == 'E')) {
    ++q;
    bool eneg = false;
    if (q != end && (*q == '-' || *q == '+')) eneg = *q++ == '-';
    if (q == end) return std::nullopt;
    int e = 0;
    while (q != end && static_cast<unsigned>(*q - '0') < 10) {
      if (e < 100000) e = e * 10 + (*q - '0');
      ++q;
    }
    exp10 += eneg ? -e : e;
  }
  if (q != end) return std::nullopt;
  if (digits <= 15 && exp10 >= -22 && exp10 <= 22) {
    double v = static_cast<double>(mantissa);
    v = exp10 < 0 ? v / kPow10[-exp10] : v * kPow10[exp10];
    return negative ? -v : v;
  }
  double v = 0;
  const char* from = (*p == '+') ? p + 1 : p;
  const auto [ptr, ec] = std::from_chars(from, end, v);
  if (ptr != end) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return negative ? -HUGE_VAL : HUGE_VAL;
  if (ec != std::errc()) return std::nullopt;
  return v;
}

int saturating_int(double value) {
  if (std::isnan(value)) return 0;
  if (value >= static_cast<double>(std::numeric_limits<int>::max())) return std::numeric_limits<int>::max();
  if (value <= static_cast<double>(std::numeric_limits<int>::min())) return std::numeric_limits<int>::min();
  return static_cast<int>(value);
}

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e || b == e) return std::nullopt;
  return v;
}

std::optional<std::uint32_t> parse_state_word(std::string_view s) {
  std::uint32_t v = 0;
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string_view trim_message(std::string_view text) {
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

}  // namespace monitor::sexpr
