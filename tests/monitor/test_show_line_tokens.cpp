// The show line tokenizer (separator masks 64 bytes at a time, token positions read off
// them) against a plain byte loop, on random texts of every length around the block size.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "monitor/show_line_tokens.h"

namespace monitor {
namespace {

bool is_separator(char c) { return c == ' ' || c == '(' || c == ')'; }

std::vector<std::pair<int, int>> reference_tokens(const std::string& s) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(s.size());) {
    if (is_separator(s[i])) {
      ++i;
      continue;
    }
    int j = i;
    while (j < static_cast<int>(s.size()) && !is_separator(s[j])) ++j;
    out.emplace_back(i, j);
    i = j;
  }
  return out;
}

// Dense: a separator every third byte or so; sparse: every tenth (long lines stay under
// kMaxTokens).
std::string random_text(std::mt19937& rng, std::size_t size, bool sparse = false) {
  static const char dense[] = "  (()) 0123456789.-abx\t\n";
  static const char few[] = " ()0123456789.-abx0123456789.-abx";
  const char* alphabet = sparse ? few : dense;
  const std::size_t n = sparse ? sizeof(few) - 1 : sizeof(dense) - 1;
  std::string s(size, ' ');
  for (char& c : s) c = alphabet[rng() % n];
  if (size > 0 && rng() % 4 == 0) s[rng() % size] = '\0';
  return s;
}

void expect_same_tokens(const std::string& text, ShowLineTokens& tokens) {
  ASSERT_TRUE(tokens.cut(text)) << text.size() << " bytes";
  const auto want = reference_tokens(text);
  ASSERT_EQ(tokens.count(), static_cast<int>(want.size())) << text.size() << " bytes";
  for (int t = 0; t < tokens.count(); ++t) {
    ASSERT_EQ(tokens.begin(t), want[static_cast<std::size_t>(t)].first) << "token " << t;
    ASSERT_EQ(tokens.end(t), want[static_cast<std::size_t>(t)].second) << "token " << t;
  }
  // Past the last token: empty tokens at the end of the line, and zero bytes after it.
  for (int t = tokens.count(); t < tokens.count() + ShowLineTokens::kSlack; ++t) {
    ASSERT_EQ(tokens.begin(t), static_cast<int>(text.size()));
    ASSERT_EQ(tokens.end(t), static_cast<int>(text.size()));
  }
  for (std::size_t i = 0; i < ShowLineTokens::kPadding; ++i) ASSERT_EQ(tokens.text()[text.size() + i], '\0');
}

TEST(ShowLineTokens, SameTokensAsAByteLoop) {
  std::mt19937 rng(7);
  auto tokens = std::make_unique<ShowLineTokens>();
  for (std::size_t size = 0; size <= 300; ++size)
    for (int k = 0; k < 8; ++k) {
      expect_same_tokens(random_text(rng, size), *tokens);
      if (::testing::Test::HasFatalFailure()) return;
    }
  for (std::size_t size : {4095u, 4096u, 4097u, 16383u, 16384u}) {
    expect_same_tokens(random_text(rng, size, true), *tokens);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // Tokens and separators in long runs, across block boundaries.
  expect_same_tokens(std::string(200, 'x') + std::string(100, ' ') + std::string(64, '1'), *tokens);
  expect_same_tokens(std::string(128, '('), *tokens);
}

TEST(ShowLineTokens, DeclinesWhatIsTooLong) {
  auto tokens = std::make_unique<ShowLineTokens>();
  EXPECT_FALSE(tokens->cut(std::string(ShowLineTokens::kMaxBytes + 1, '1')));
  std::string many;
  for (int i = 0; i <= ShowLineTokens::kMaxTokens; ++i) many += "1 ";
  EXPECT_FALSE(tokens->cut(many));
  EXPECT_TRUE(tokens->cut(many.substr(0, 2 * ShowLineTokens::kMaxTokens)));
  EXPECT_EQ(tokens->count(), ShowLineTokens::kMaxTokens);
}

TEST(ShowLineTokens, SeparatorMaskAsAByteLoop) {
  std::mt19937 rng(11);
  for (int k = 0; k < 20000; ++k) {
    const std::string block = random_text(rng, 64);
    ASSERT_EQ(separator_mask(block.data()), separator_mask_scalar(block.data())) << block;
  }
}

}  // namespace
}  // namespace monitor
