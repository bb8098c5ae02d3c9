#include "text/safe_json.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "text/safe_text.h"

namespace {

using nlohmann::json;
using namespace std::string_literals;

TEST(JsonDump, WritesWhatStrictDumpWouldThrowOn) {
  const json j = {{"teams", {{"left", "\x1b]0;x\x07\xff\xc3"}, {"right", "ok"}}}};
  EXPECT_THROW((void)j.dump(), json::type_error);  // the abort of issue #13
  const json back = json::parse(text::json_dump(j));
  EXPECT_EQ(back["teams"]["left"], "\x1b]0;x\x07\xEF\xBF\xBD\xEF\xBF\xBD");
  EXPECT_EQ(back["teams"]["right"], "ok");
}

TEST(JsonDump, RepairsKeysToo) {
  json j = json::object();
  j["bad\xfe key"] = 1;
  EXPECT_EQ(json::parse(text::json_dump(j)).begin().key(), "bad\xEF\xBF\xBD key");
}

// nlohmann's replace handler and text::valid_utf8 agree, so the JSON of a string is the
// JSON of its repaired text; strings longer than the serializer's 512-byte buffer included.
TEST(JsonDump, ReplacesExactlyAsValidUtf8Does) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 600; ++k) {
    std::string s(rng() % (k < 500 ? 40 : 3000), '\0');
    for (char& c : s) c = static_cast<char>(rng() % 3 == 0 ? 'a' + rng() % 26 : rng() % 256);
    ASSERT_EQ(json::parse(text::json_dump(json(s))).get<std::string>(), text::valid_utf8(s)) << k;
  }
}

TEST(JsonDump, LeavesNoRawControlCharacterInTheText) {
  const std::string s = "del\x7f c1\xC2\x9B rlo\xE2\x80\xAE ls\xE2\x80\xA8 esc\x1b nul\0"s;
  const std::string dumped = text::json_dump(json(s));
  EXPECT_EQ(dumped, "\"del\\u007f c1\\u009b rlo\\u202e ls\\u2028 esc\\u001b nul\\u0000\"");
  EXPECT_EQ(json::parse(dumped).get<std::string>(), s);  // the same value, only written safely
}

TEST(JsonDump, IndentsLikeDump) {
  const json j = {{"a", 1}, {"b", {1, 2}}, {"c", "x"}};
  EXPECT_EQ(text::json_dump(j, 2), j.dump(2));
  EXPECT_EQ(text::json_dump(j), j.dump());
}

}  // namespace
