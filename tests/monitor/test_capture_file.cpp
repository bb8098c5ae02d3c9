// The capture reader on the real fixtures and on damaged bytes.
#include <gtest/gtest.h>

#include <zlib.h>

#include <algorithm>

#include "tests/support/capture_file.h"
#include "tests/monitor/loopback_server.h"

namespace monitor {
namespace {

using testing::fixture_path;

#define REQUIRE_FIXTURE(var, name)                                                        \
  const auto var = fixture_path(name);                                                    \
  if (!var) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR"

std::size_t count_tok(const CaptureLoad& load, std::string_view tok) {
  return static_cast<std::size_t>(std::count_if(load.records.begin(), load.records.end(),
                                                [&](const auto& r) { return r.tok == tok; }));
}

TEST(CaptureFile, Game4CountsMatchTheReadme) {
  REQUIRE_FIXTURE(path, "game4_nocoach_commands_monitor_v5.bin.gz");
  const CaptureLoad load = load_capture(*path);
  ASSERT_FALSE(load.error) << *load.error;
  ASSERT_EQ(load.records.size(), 331u);
  EXPECT_EQ(count_tok(load, "show"), 299u);
  EXPECT_EQ(count_tok(load, "msg"), 12u);
  EXPECT_EQ(count_tok(load, "player_type"), 18u);
  EXPECT_EQ(load.records[0].tok, "server_param");
  EXPECT_TRUE(load.records[0].bytes.starts_with("(server_param "));
  EXPECT_EQ(load.records[0].bytes.back(), '\0');
  EXPECT_EQ(load.records[0].port, 40385);
  EXPECT_NEAR(load.records[0].t, 0.029667, 1e-9);
  // Times never go backwards and shows carry their cycle.
  for (std::size_t i = 1; i < load.records.size(); ++i)
    EXPECT_GE(load.records[i].t, load.records[i - 1].t) << i;
  EXPECT_EQ(load.records.back().tok, "show");
  EXPECT_EQ(load.records.back().cycle, 200);
}

TEST(CaptureFile, Game1HasEveryDatagram) {
  REQUIRE_FIXTURE(path, "game1_monitor_v5.bin.gz");
  const CaptureLoad load = load_capture(*path);
  ASSERT_FALSE(load.error) << *load.error;
  EXPECT_EQ(load.records.size(), 9342u);
  EXPECT_EQ(count_tok(load, "show"), 9316u);
  const auto longest = std::max_element(load.records.begin(), load.records.end(),
                                        [](auto& a, auto& b) { return a.bytes.size() < b.bytes.size(); });
  EXPECT_EQ(longest->bytes.size(), 4068u);
}

TEST(CaptureFile, CompressedRecordsAreKeptAsSent) {
  REQUIRE_FIXTURE(path, "nogame_commands_monitor_v5.bin.gz");
  const CaptureLoad load = load_capture(*path);
  ASSERT_FALSE(load.error) << *load.error;
  EXPECT_EQ(count_tok(load, "?"), 11u);
  EXPECT_EQ(static_cast<unsigned char>(load.records.back().bytes[0]), 0x78);
}

TEST(CaptureFile, SendsFile) {
  REQUIRE_FIXTURE(path, "game4_nocoach_commands_monitor_v5.tx.jsonl.gz");
  std::string error;
  const auto sends = load_capture_sends(*path, &error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_EQ(sends.size(), 8u);
  EXPECT_EQ(sends[0].data, std::string("(dispinit version 5)\0", 21));
  EXPECT_EQ(sends[0].to_port, 6000);
  EXPECT_EQ(sends[1].data, std::string("(dispplayer 1 7 -160 320 -45)\0", 30));
  EXPECT_EQ(sends[1].cycle, 40);
  EXPECT_EQ(sends.back().data, std::string("(dispbye)\0", 10));
}

std::string record(std::string_view bytes) {
  std::string out(4, '\0');
  const auto n = static_cast<std::uint32_t>(bytes.size());
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  return out + std::string(bytes);
}

TEST(CaptureFile, TruncatedDataKeepsTheRecordsBeforeTheFault) {
  const std::string plain = record("(show 1)") + record("(show 2)") + record("(show 3)");
  const CaptureLoad whole = parse_capture_bytes(plain);
  ASSERT_FALSE(whole.error);
  ASSERT_EQ(whole.records.size(), 3u);
  EXPECT_EQ(whole.records[2].bytes, "(show 3)");

  const CaptureLoad cut = parse_capture_bytes(std::string_view(plain).substr(0, plain.size() - 3));
  ASSERT_TRUE(cut.error);
  EXPECT_EQ(cut.records.size(), 2u);
  EXPECT_NE(cut.error->find("record 2 at byte 24"), std::string::npos) << *cut.error;

  const CaptureLoad short_length = parse_capture_bytes(std::string_view(plain).substr(0, 26));
  ASSERT_TRUE(short_length.error);
  EXPECT_EQ(short_length.records.size(), 2u);
}

TEST(CaptureFile, GzipInMemoryAndCorruptGzip) {
  const std::string plain = record("(show 1)") + record("(show 2)");
  std::string gz(256, '\0');
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  z.avail_in = static_cast<uInt>(plain.size());
  z.next_out = reinterpret_cast<Bytef*>(gz.data());
  z.avail_out = static_cast<uInt>(gz.size());
  ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  gz.resize(z.total_out);
  deflateEnd(&z);

  const CaptureLoad load = parse_capture_bytes(gz);
  ASSERT_FALSE(load.error);
  ASSERT_EQ(load.records.size(), 2u);
  EXPECT_EQ(load.records[1].bytes, "(show 2)");

  const CaptureLoad truncated = parse_capture_bytes(std::string_view(gz).substr(0, gz.size() - 10));
  EXPECT_TRUE(truncated.error);
}

TEST(CaptureFile, MissingFileIsAnError) {
  const CaptureLoad load = load_capture("/nonexistent/capture.bin.gz");
  ASSERT_TRUE(load.error);
  EXPECT_NE(load.error->find("/nonexistent/capture.bin.gz"), std::string::npos);
  EXPECT_TRUE(load.records.empty());
}

}  // namespace
}  // namespace monitor
