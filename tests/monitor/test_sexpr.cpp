// The S-expression reader and rcssserver's number forms.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <string>

#include "monitor/sexpr.h"
#include "test_rcg_util.h"

namespace monitor::sexpr {
namespace {

std::vector<Token> all_tokens(std::string_view text, int depth = kDefaultMaxDepth) {
  Reader r(text, depth);
  std::vector<Token> out;
  while (true) {
    const Token t = r.next();
    out.push_back(t);
    if (t.kind == TokenKind::End || t.kind == TokenKind::Error) return out;
  }
}

TEST(Sexpr, TokensAreViewsIntoTheBufferWithOffsets) {
  const std::string text = "(msg 12 1 \"x y\")";
  const auto t = all_tokens(text);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[0].kind, TokenKind::Open);
  EXPECT_EQ(t[1].text, "msg");
  EXPECT_EQ(t[1].offset, 1u);
  EXPECT_EQ(t[1].text.data(), text.data() + 1);  // zero-copy
  EXPECT_EQ(t[2].text, "12");
  EXPECT_EQ(t[4].kind, TokenKind::String);
  EXPECT_EQ(t[4].text, "x y");
  EXPECT_EQ(t[4].offset, 10u);
  EXPECT_EQ(t[5].kind, TokenKind::Close);
  EXPECT_EQ(t[6].kind, TokenKind::End);
}

TEST(Sexpr, TrailingNulAndNewlineAreWhitespace) {
  const std::string text("(ok move)\n\0", 11);
  const auto t = all_tokens(text);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.back().kind, TokenKind::End);
  EXPECT_EQ(trim_message(text), "(ok move)");
}

TEST(Sexpr, UnbalancedAndUnterminatedInputsAreErrorsWithOffsets) {
  {
    Reader r("(a (b)");
    while (r.next().kind != TokenKind::Error) {
    }
    EXPECT_EQ(r.error_offset(), 6u);
    EXPECT_NE(r.error().find("unbalanced"), std::string_view::npos);
  }
  {
    Reader r("(a))");
    Token t;
    while ((t = r.next()).kind != TokenKind::Error) {
    }
    EXPECT_EQ(r.error_offset(), 3u);
  }
  {
    Reader r("(a \"open");
    Token t;
    while ((t = r.next()).kind != TokenKind::Error) {
    }
    EXPECT_EQ(r.error_offset(), 3u);
    EXPECT_NE(r.error().find("unterminated"), std::string_view::npos);
  }
}

TEST(Sexpr, DeepNestingStopsAtTheDepthLimitWithoutRecursion) {
  const std::string bomb(1'000'000, '(');
  Reader r(bomb, 32);
  Token t;
  int opens = 0;
  while ((t = r.next()).kind == TokenKind::Open) ++opens;
  EXPECT_EQ(opens, 32);
  EXPECT_EQ(t.kind, TokenKind::Error);
  EXPECT_EQ(r.error_offset(), 32u);
  EXPECT_EQ(r.next().kind, TokenKind::Error);  // stays failed
}

TEST(Sexpr, SkipListSkipsNestedContent) {
  Reader r("(show (tm a b (x (y))) (b))");
  r.next();
  r.next();
  r.next();  // (tm
  ASSERT_TRUE(r.skip_list());
  EXPECT_EQ(r.depth(), 1);
  EXPECT_EQ(r.next().kind, TokenKind::Open);
  EXPECT_EQ(r.next().text, "b");
}

TEST(Sexpr, UnescapedMessageTextRunsToTheLastQuote) {
  // Real bytes: a game2 coach message quotes inside the quoted text (protocol doc §8).
  const std::string text =
      "(msg 423 1 \"(online_coach_left 423 (freeform \"(pt --J---Q-H-E)\"))\")";
  Reader r(text);
  r.next();
  r.next();
  r.next();
  r.next();
  const auto body = r.rest_as_unescaped_text();
  ASSERT_TRUE(body);
  EXPECT_EQ(*body, "(online_coach_left 423 (freeform \"(pt --J---Q-H-E)\"))");
  EXPECT_EQ(r.next().kind, TokenKind::Close);
  EXPECT_EQ(r.next().kind, TokenKind::End);

  Reader no_quote("(msg 1 1 abc)");
  no_quote.next();
  no_quote.next();
  no_quote.next();
  no_quote.next();
  EXPECT_FALSE(no_quote.rest_as_unescaped_text());
}

TEST(Sexpr, NumbersAsTheServerPrintsThem) {
  EXPECT_EQ(parse_double("0"), 0.0);
  const auto neg_zero = parse_double("-0");
  ASSERT_TRUE(neg_zero);
  EXPECT_EQ(*neg_zero, 0.0);
  EXPECT_TRUE(std::signbit(*neg_zero));
  EXPECT_EQ(parse_double("1e-04"), 1e-4);
  EXPECT_EQ(parse_double("-49.1263"), -49.1263);
  EXPECT_EQ(parse_double("130600"), 130600.0);
  EXPECT_EQ(parse_double("0.0467"), 0.0467);
  EXPECT_EQ(parse_double("1.30555e+06"), 1.30555e6);
  EXPECT_EQ(parse_double("125.096"), 125.096);
  // Beyond the fast path: many digits and large exponents still round correctly.
  EXPECT_EQ(parse_double("0.12345678901234567890"), 0.12345678901234567890);
  EXPECT_EQ(parse_double("1e300"), 1e300);
  EXPECT_EQ(parse_double("4.9406564584124654e-324"), 4.9406564584124654e-324);
  for (const char* bad : {"", "-", "1.2.3", "abc", "1e", "0x9", "12a", "nan", "."})
    EXPECT_FALSE(parse_double(bad)) << bad;
}

TEST(Sexpr, FastPathMatchesFromCharsOnEveryNumberOfARealShow) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string log = monitor::test::gunzip_file(monitor::test::fixture_path("game4_short_v6.rcg.gz"));
  Reader r(log, 64);
  int checked = 0;
  Token t;
  while ((t = r.next()).kind != TokenKind::End && t.kind != TokenKind::Error) {
    if (t.kind != TokenKind::Atom) continue;
    double expected = 0;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), expected);
    if (ec != std::errc() || end != t.text.data() + t.text.size()) continue;
    const auto got = parse_double(t.text);
    ASSERT_TRUE(got) << t.text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(*got), std::bit_cast<std::uint64_t>(expected)) << t.text;
    ++checked;
  }
  EXPECT_GT(checked, 100000);
}

TEST(Sexpr, IntegersAndStateWords) {
  EXPECT_EQ(parse_int("-37"), -37);
  EXPECT_EQ(parse_int("8000"), 8000);
  EXPECT_FALSE(parse_int("1.5"));
  EXPECT_FALSE(parse_int("99999999999"));
  EXPECT_EQ(parse_state_word("0"), 0u);
  EXPECT_EQ(parse_state_word("0x9"), 0x9u);
  EXPECT_EQ(parse_state_word("0x40001"), 0x40001u);
  EXPECT_EQ(parse_state_word("0x80000"), 0x80000u);
  EXPECT_FALSE(parse_state_word("0x"));
  EXPECT_FALSE(parse_state_word("0xZZ"));
  EXPECT_FALSE(parse_state_word(""));
}

}  // namespace
}  // namespace monitor::sexpr
