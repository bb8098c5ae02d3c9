// Binary game logs. The fixtures hold none, so each test builds one in memory from the
// REAL records of game1's v2 monitor capture, re-framed as rcss-protocol.md §7 lays out a
// v3 log: "ULG" 3, then `short mode` + payload records: the params and player types as they
// came, and per show a PM_MODE record when the play mode changed, a TEAM_MODE record
// when the teams changed, then SHOW_MODE + short_showinfo_t2 (the show without pmode and
// teams). Read back, it must give the v2 stream's timeline.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "monitor/binary_log_reader.h"
#include "monitor/binary_monitor.h"
#include "monitor/log_summary.h"
#include "monitor/message_decoder.h"
#include "monitor/rcg_reader.h"
#include "tests/monitor/test_rcg_util.h"
#include "tests/support/cli_run.h"

namespace monitor {
namespace {

constexpr const char* kV2 = "game1_monitor_v2_first300.bin.gz";

std::string be16(int v) {
  return {static_cast<char>((v >> 8) & 0xFF), static_cast<char>(v & 0xFF)};
}

// The v2 datagrams re-framed as a v3 log (see the top of the file).
std::string v3_log_from_v2_capture(const std::vector<std::string>& datagrams) {
  std::string log(kBinaryLogV3Magic);
  std::optional<char> last_mode;
  std::optional<std::string> last_teams;
  for (const std::string& d : datagrams) {
    const int mode = (static_cast<unsigned char>(d[0]) << 8) | static_cast<unsigned char>(d[1]);
    const std::string_view body = std::string_view(d).substr(4);  // dispinfo_t2's union
    switch (static_cast<DispMode>(mode)) {
      case DispMode::ServerParams: log += be16(mode) + std::string(body.substr(0, kServerParamsBytes)); break;
      case DispMode::PlayerParams: log += be16(mode) + std::string(body.substr(0, kPlayerParamsBytes)); break;
      case DispMode::PlayerType: log += be16(mode) + std::string(body.substr(0, kPlayerTypeBytes)); break;
      case DispMode::Show: {
        const char pmode = body[0];
        const std::string teams(body.substr(2, kTeamPairBytes));
        if (last_mode != pmode) log += be16(static_cast<int>(DispMode::PlayMode)) + pmode;
        if (last_teams != teams) log += be16(static_cast<int>(DispMode::Team)) + teams;
        last_mode = pmode;
        last_teams = teams;
        log += be16(mode) + std::string(body.substr(40, kShortShowInfoV2Bytes));
        break;
      }
      default: ADD_FAILURE() << "the v2 capture has a record of mode " << mode;
    }
  }
  return log;
}

std::string gzip(const std::string& data) {
  z_stream zs{};
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&zs, data.size()) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(out.size() - zs.avail_out);
  deflateEnd(&zs);
  return out;
}

struct Fixture {
  std::vector<std::string> datagrams;
  Timeline stream;  // the v2 capture decoded as a monitor stream
  std::string log;  // the same records as a v3 log
};

const Fixture& fixture() {
  static const std::unique_ptr<Fixture> f = [] {
    auto f = std::make_unique<Fixture>();
    f->datagrams = test::capture_datagrams(kV2);
    for (const auto& d : f->datagrams) apply_datagram(d, f->stream);
    f->log = v3_log_from_v2_capture(f->datagrams);
    return f;
  }();
  return *f;
}

TEST(BinaryLog, V3LogReadsBackToTheV2StreamsTimeline) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const Fixture& f = fixture();
  ASSERT_EQ(f.stream.size(), 410u);
  for (const bool packed : {false, true}) {
    const LoadResult r = load_rcg_bytes(packed ? gzip(f.log) : f.log);
    ASSERT_FALSE(r.error) << r.error->message;
    EXPECT_EQ(r.log_version, 3);
    EXPECT_EQ(r.gzip, packed);
    EXPECT_EQ(r.text_bytes, f.log.size());
    test::expect_equal_timelines(*r.timeline, f.stream);
  }
}

// Fed in pieces of every awkward size, records cut anywhere between two pieces.
TEST(BinaryLog, RecordsCutBetweenPiecesReadTheSame) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const Fixture& f = fixture();
  for (const std::size_t step : {1u, 3u, 1429u, 4096u, 100000u}) {
    Timeline timeline;
    BinaryLogReader reader(timeline);
    for (std::size_t at = 0; at < f.log.size(); at += step)
      ASSERT_TRUE(reader.feed(std::string_view(f.log).substr(at, step))) << reader.error()->message;
    ASSERT_TRUE(reader.finish()) << reader.error()->message;
    EXPECT_EQ(reader.offset(), f.log.size());
    ASSERT_EQ(timeline.size(), f.stream.size()) << "pieces of " << step;
    EXPECT_EQ(timeline.world(timeline.size() - 1), f.stream.world(f.stream.size() - 1));
    EXPECT_EQ(timeline.play_mode_changes(), f.stream.play_mode_changes());
  }
}

// Cut at many offsets or with a record's mode broken: every record before the fault is
// kept and the fault names its byte offset; nothing crashes.
TEST(BinaryLog, CutOrCorruptLogsKeepTheirValidPrefix) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const Fixture& f = fixture();
  // Where each record starts, from a clean read.
  std::vector<std::size_t> starts;
  {
    Timeline timeline;
    BinaryLogReader reader(timeline);
    std::size_t at = kBinaryLogV3Magic.size();
    ASSERT_TRUE(reader.feed(std::string_view(f.log).substr(0, at)));
    // Feed one byte at a time past each record boundary to learn where records end.
    while (at < f.log.size()) {
      const std::uint64_t before = reader.records();
      ASSERT_TRUE(reader.feed(std::string_view(f.log).substr(at, 1)));
      ++at;
      if (reader.records() != before) starts.push_back(at);
    }
  }
  ASSERT_GT(starts.size(), 430u);
  for (std::size_t cut = 5; cut < f.log.size(); cut += 1777) {
    const LoadResult r = load_rcg_bytes(std::string_view(f.log).substr(0, cut));
    const bool on_boundary = cut == 4 || std::find(starts.begin(), starts.end(), cut) != starts.end();
    if (on_boundary) {
      EXPECT_FALSE(r.error) << "cut at " << cut << ": " << r.error->message;
      continue;
    }
    ASSERT_TRUE(r.error) << "cut at " << cut;
    EXPECT_NE(r.error->message.find("byte"), std::string::npos);
    // The fault is at the start of the cut record; everything before it was read.
    const auto kept = std::upper_bound(starts.begin(), starts.end(), cut);
    const std::size_t record_start = kept == starts.begin() ? 4 : *(kept - 1);
    EXPECT_EQ(r.error->byte_offset, record_start) << "cut at " << cut;
    EXPECT_LE(r.timeline->size(), f.stream.size());
    for (std::size_t i = 0; i < r.timeline->size(); ++i) ASSERT_EQ(r.timeline->world(i), f.stream.world(i));
  }
  // An unknown mode in the middle: what came before stays, the error says where.
  const std::size_t middle = starts[starts.size() / 2];
  std::string broken = f.log;
  broken[middle] = 0x40;
  const LoadResult r = load_rcg_bytes(broken);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->byte_offset, middle);
  EXPECT_NE(r.error->message.find("is not a v3 log record"), std::string::npos) << r.error->message;
  EXPECT_GT(r.timeline->size(), 100u);
}

// v1 and v2 logs hold v1 structs: a v1 log is the dispinfo_t structs back to back, which
// is exactly what game1's v1 capture received, so its datagrams concatenated are one; a v2
// log is "ULG" 2 and SHOW_MODE + showinfo_t records, re-framed from the same datagrams.
TEST(BinaryLog, V1AndV2LogsReadBackToTheV1StreamsTimeline) {
  constexpr const char* kV1 = "game1_monitor_v1_first300.bin.gz";
  FIELDLENS_REQUIRE_FIXTURE(kV1);
  const auto datagrams = test::capture_datagrams(kV1);
  Timeline stream;
  for (const auto& d : datagrams) ASSERT_EQ(apply_datagram(d, stream).kind, DecodeOutcome::Show);
  std::string v1_log, v2_log(kBinaryLogV2Magic);
  for (const auto& d : datagrams) {
    v1_log += d;
    v2_log += d.substr(0, 2) + d.substr(2, kShowInfoV1Bytes);
  }
  for (const auto& [log, version] : {std::pair{v1_log, 1}, std::pair{v2_log, 2}}) {
    const LoadResult r = load_rcg_bytes(log);
    ASSERT_FALSE(r.error) << "v" << version << ": " << r.error->message;
    EXPECT_EQ(r.log_version, version);
    test::expect_equal_timelines(*r.timeline, stream);
    // Cut inside the last record: all the others are kept, the fault is at its start.
    const std::size_t last = version == 1 ? log.size() - kDispInfoV1Bytes : log.size() - 2 - kShowInfoV1Bytes;
    const LoadResult cut = load_rcg_bytes(std::string_view(log).substr(0, log.size() - 100));
    ASSERT_TRUE(cut.error);
    EXPECT_EQ(cut.error->byte_offset, last);
    EXPECT_EQ(cut.timeline->size(), stream.size() - 1);
  }
}

// `fieldlens info` on a v3 log file, as a user runs it: the summary of the same game.
TEST(BinaryLog, InfoSummarisesAV3Log) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const Fixture& f = fixture();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("fieldlens_v3_" + std::to_string(::getpid()) + ".rcg");
  {
    std::ofstream out(path, std::ios::binary);
    out << f.log;
  }
  const auto run = fieldlens::test::run_fieldlens("info --json " + path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  const LogSummary s = summarize(f.stream);
  EXPECT_EQ(j["log_version"], 3);
  EXPECT_EQ(j["shows"], s.shows);
  EXPECT_EQ(j["first_cycle"], s.first_cycle);
  EXPECT_EQ(j["last_cycle"], s.last_cycle);
  EXPECT_EQ(j["teams"]["left"], "HeliosNorth");
  EXPECT_EQ(j["teams"]["right"], "HeliosSouth");
  EXPECT_EQ(j["score"]["left"], s.left_score);
  EXPECT_EQ(j["score"]["right"], s.right_score);
  for (const auto& [name, count] : s.play_modes) EXPECT_EQ(j["playmodes"][name], count) << name;
  EXPECT_EQ(j["playmodes"].size(), s.play_modes.size());
}

}  // namespace
}  // namespace monitor
