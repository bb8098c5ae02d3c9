#pragma once
// Helpers for the monitor-logs tests: where the fixtures are and how to read them.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "monitor/timeline.h"
#include "tests/support/fixture_files.h"

namespace monitor::test {

inline std::string fixture_path(const std::string& name) {
  return std::string(FIELDLENS_FIXTURES_DIR) + "/" + name;
}

inline bool have_fixture(const std::string& name) {
  return std::filesystem::exists(fixture_path(name));
}

#define FIELDLENS_REQUIRE_FIXTURE(name)                                                   \
  do {                                                                                    \
    if (!::monitor::test::have_fixture(name))                                             \
      GTEST_SKIP() << "fixture " << ::monitor::test::fixture_path(name)                   \
                   << " is absent (set FIELDLENS_FIXTURES_DIR)";                          \
  } while (0)

// Two timelines hold the same game: every show with its key, the side tables, the parameters.
inline void expect_equal_timelines(const Timeline& a, const Timeline& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.key(i), b.key(i)) << "show " << i;
    ASSERT_EQ(a.world(i), b.world(i)) << "show " << i;
  }
  EXPECT_EQ(a.play_mode_changes(), b.play_mode_changes());
  EXPECT_EQ(a.score_changes(), b.score_changes());
  EXPECT_EQ(a.messages(), b.messages());
  EXPECT_EQ(a.params(), b.params());
  EXPECT_EQ(a.current_teams(), b.current_teams());
}

using fieldlens::test::gunzip_file;
using fieldlens::test::read_file;

// One zlib datagram of a compressed monitor stream (sync flush, no stream end).
inline std::optional<std::string> inflate_datagram(const std::string& in) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) return std::nullopt;
  std::string out(1 << 16, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = inflate(&zs, Z_SYNC_FLUSH);
  out.resize(out.size() - zs.avail_out);
  inflateEnd(&zs);
  if (rc != Z_OK && rc != Z_STREAM_END) return std::nullopt;
  return out;
}

// The datagrams of a capture: gzip of [uint32 LE length][bytes] records.
inline std::vector<std::string> capture_datagrams(const std::string& name) {
  const std::string raw = gunzip_file(fixture_path(name));
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at + 4 <= raw.size()) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    at += 4;
    if (at + len > raw.size()) break;
    out.emplace_back(raw.substr(at, len));
    at += len;
  }
  return out;
}

}  // namespace monitor::test
