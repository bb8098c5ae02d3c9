#include "text/safe_text.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace {

using namespace std::string_literals;
const std::string R(text::kReplacementCharacter);  // U+FFFD

std::string random_bytes(std::mt19937_64& rng, std::size_t n) {
  std::string s(n, '\0');
  for (char& c : s) {
    // Mostly the bytes that make UTF-8 hard (leads, continuations, controls), some ASCII.
    const unsigned r = rng() % 4;
    c = static_cast<char>(r == 0 ? 0x20 + rng() % 0x5F : r == 1 ? 0x80 + rng() % 0x40 : rng() % 256);
  }
  return s;
}

// Every code point decoded from valid UTF-8 `s` (the test's own oracle, by the definition).
bool has_control_code_point(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char b = static_cast<unsigned char>(s[i]);
    char32_t cp = b;
    std::size_t n = 1;
    if (b >= 0xF0) cp = b & 0x07, n = 4;
    else if (b >= 0xE0) cp = b & 0x0F, n = 3;
    else if (b >= 0xC0) cp = b & 0x1F, n = 2;
    for (std::size_t k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F ||
        (cp >= 0x2028 && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069))
      return true;
    i += n;
  }
  return false;
}

TEST(ValidUtf8, KeepsValidTextByteForByte) {
  for (const std::string& s : {""s, "HeliosNorth"s, "H\xC3\xA9lios"s, "\xE3\x83\x98\xE3\x83\xAA\xE3\x82\xAA\xE3\x82\xB9"s,
                              "\x7F\xC2\x80\xDF\xBF\xE0\xA0\x80\xEF\xBF\xBF\xF0\x90\x80\x80\xF4\x8F\xBF\xBF"s,
                              "\xEF\xBF\xBD"s, "nul\0inside"s}) {
    EXPECT_TRUE(text::is_valid_utf8(s)) << s;
    EXPECT_EQ(text::valid_utf8(s), s);
  }
}

// The example of Unicode 15 §3.9 Table 3-8: one U+FFFD per maximal subpart.
TEST(ValidUtf8, ReplacesEachMaximalSubpartOnce) {
  EXPECT_EQ(text::valid_utf8("\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64"),
            "a" + R + R + R + "b" + R + "c" + R + R + "d");
  EXPECT_EQ(text::valid_utf8("\xE2\x82" "A"), R + "A");    // a truncated 3-byte sequence
  EXPECT_EQ(text::valid_utf8("ok\xE2\x82"), "ok" + R);     // ... at the very end
  EXPECT_EQ(text::valid_utf8("\xC0\x80"), R + R);          // overlong NUL: C0 is never a lead
  EXPECT_EQ(text::valid_utf8("\xE0\x80\x80"), R + R + R);  // overlong: E0 needs A0..BF next
  EXPECT_EQ(text::valid_utf8("\xED\xA0\x80"), R + R + R);  // a surrogate: ED needs 80..9F next
  EXPECT_EQ(text::valid_utf8("\xF0\x80\x80\x80"), R + R + R + R);
  EXPECT_EQ(text::valid_utf8("\xF4\x90\x80\x80"), R + R + R + R);  // past U+10FFFF
  EXPECT_EQ(text::valid_utf8("\xF5\xFF\xFE"), R + R + R);
  EXPECT_EQ(text::valid_utf8("\xF0\x9F\x98"), R);  // 3 of 4 bytes of an emoji: one subpart
  EXPECT_FALSE(text::is_valid_utf8("\xC3"));
}

TEST(ValidUtf8, AlwaysGivesValidUtf8AndIsIdempotent) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 2000; ++k) {
    const std::string s = random_bytes(rng, rng() % 64);
    const std::string v = text::valid_utf8(s);
    ASSERT_TRUE(text::is_valid_utf8(v));
    ASSERT_EQ(text::valid_utf8(v), v);
  }
}

TEST(TerminalSafe, EscapesWhatATerminalWouldActOn) {
  EXPECT_EQ(text::terminal_safe("\x1b]0;pwned\x07"), "\\x1b]0;pwned\\x07");  // set-title sequence
  EXPECT_EQ(text::terminal_safe("\x1b[2J\x1b[H"), "\\x1b[2J\\x1b[H");        // clear, cursor home
  EXPECT_EQ(text::terminal_safe("a\0b"s), "a\\x00b");
  EXPECT_EQ(text::terminal_safe("one\ntwo\r\tx\x7f"), "one\\ntwo\\r\\tx\\x7f");
  EXPECT_EQ(text::terminal_safe("\xC2\x9B" "31m"), "\\u009b31m");             // C1 CSI
  EXPECT_EQ(text::terminal_safe("abc\xE2\x80\xAE" "fed"), "abc\\u202efed");  // right-to-left override
  EXPECT_EQ(text::terminal_safe("\x9B" "31m"), R + "31m");                    // a lone C1 byte: not UTF-8
  EXPECT_EQ(text::terminal_safe("H\xC3\xA9lios \\ back"), "H\xC3\xA9lios \\ back");
}

TEST(TerminalSafe, RandomBytesComeOutValidAndWithoutControls) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 2000; ++k) {
    const std::string s = text::terminal_safe(random_bytes(rng, rng() % 80));
    ASSERT_TRUE(text::is_valid_utf8(s));
    ASSERT_FALSE(has_control_code_point(s)) << s;
  }
}

TEST(Shortened, CutsAtACharacterBoundary) {
  EXPECT_EQ(text::shortened("short", 10), "short");
  EXPECT_EQ(text::shortened(std::string(10000, 'R'), 40), std::string(40, 'R') + "...");
  // "é" is 2 bytes at [3, 5): a cut at 4 would split it.
  EXPECT_EQ(text::shortened("abc\xC3\xA9xyz", 4), "abc...");
  EXPECT_TRUE(text::is_valid_utf8(text::shortened("\xE3\x83\x98\xE3\x83\xAA", 4)));
}

TEST(FileNameSafe, KeepsPortableNamesAndNothingElse) {
  EXPECT_EQ(text::file_name_safe("HeliosNorth_4-vs-HeliosSouth_5.rcg"), "HeliosNorth_4-vs-HeliosSouth_5.rcg");
  EXPECT_EQ(text::file_name_safe("../../etc/passwd"), "etc_passwd");
  EXPECT_EQ(text::file_name_safe("-rf"), "rf");
  EXPECT_EQ(text::file_name_safe(".hidden"), "hidden");
  EXPECT_EQ(text::file_name_safe("a b\x1b[2J\xff\xfe"), "a_b_2J_");
  EXPECT_EQ(text::file_name_safe(""), "unnamed");
  EXPECT_EQ(text::file_name_safe("\x1b\x07/.."), "unnamed");
  EXPECT_EQ(text::file_name_safe(std::string(10000, 'R')).size(), 64u);
  EXPECT_EQ(text::file_name_safe("abcdef", 3), "abc");
}

}  // namespace
