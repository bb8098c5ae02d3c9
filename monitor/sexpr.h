#pragma once
// A zero-copy S-expression reader for rcssserver's text protocol: a pull tokenizer over
// the caller's buffer (tokens are string_views into it), no allocation, no recursion,
// a depth limit against nesting bombs, and byte offsets in every error.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace monitor::sexpr {

enum class TokenKind : std::uint8_t { Open, Close, Atom, String, End, Error };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;   // Atom: the atom; String: the contents without the quotes
  std::size_t offset = 0;  // of the token's first byte in the buffer
};

inline constexpr int kDefaultMaxDepth = 32;

class Reader {
 public:
  explicit Reader(std::string_view text, int max_depth = kDefaultMaxDepth)
      : text_(text), max_depth_(max_depth) {}

  Token next();
  Token peek();
  int depth() const { return depth_; }
  std::size_t offset() const { return pos_; }
  std::string_view text() const { return text_; }
  // Set once next() returned Error: what went wrong (static text) and where.
  std::string_view error() const { return error_; }
  std::size_t error_offset() const { return error_offset_; }

  // Skips to just after the Close that ends the list at the current depth
  // (the innermost open list). False on End/Error.
  bool skip_list();

  // Message texts are not escaped: "(a "b") c" is one text. At a '"' (after optional
  // spaces), returns the text up to the LAST '"' of the buffer that is followed only by
  // ')' / whitespace / NUL, and leaves the reader after it. nullopt when there is none.
  std::optional<std::string_view> rest_as_unescaped_text();

 private:
  Token fail(std::string_view why, std::size_t at);

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  int max_depth_;
  std::string_view error_;
  std::size_t error_offset_ = 0;
  bool has_peek_ = false;
  Token peeked_;
};

// Numbers as rcssserver prints them: "-0", "1e-04", "12", "-49.1263", "130600".
// The whole view must be the number. Exact (correctly rounded) like std::from_chars.
std::optional<double> parse_double(std::string_view text);
std::optional<int> parse_int(std::string_view text);
// A number from a log as an int, saturated at int's range (NaN: 0): a damaged log may say
// 1e44 where a count belongs, and converting that unsaturated is undefined behaviour.
int saturating_int(double value);
// A player state word: hex with 0x prefix ("0x40001") or plain "0" / decimal.
std::optional<std::uint32_t> parse_state_word(std::string_view text);

// Trims trailing NULs, CR/LF and spaces (datagram terminators, log line ends).
std::string_view trim_message(std::string_view text);

}  // namespace monitor::sexpr
