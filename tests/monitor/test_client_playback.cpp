// Every monitor capture in the fixtures played through the loopback peer into a live
// client: its timeline equals the one decoded straight from the capture's records, and
// where a game log of the same match exists, the two agree on every position.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <iterator>
#include <memory>

#include "monitor/capture_file.h"
#include "monitor/message_decoder.h"
#include "monitor/monitor_client.h"
#include "monitor/rcg_reader.h"
#include "monitor/timeline.h"
#include "tests/monitor/loopback_server.h"
#include "tests/monitor/test_client_support.h"

namespace monitor {
namespace {

using namespace std::chrono_literals;
using testing::decode_straight;
using testing::fixture_path;
using testing::LoopbackServer;
using testing::wait_until;

struct LiveRun {
  std::shared_ptr<Timeline> timeline = std::make_shared<Timeline>();
  ClientStatus status;
  std::vector<ServerReply> replies;
  std::vector<testing::ReceivedCommand> sent;  // what the client sent, as the server got it
};

// Plays `records` as fast as the socket takes them into a client with a timeline sink.
LiveRun play_live(const std::vector<CaptureRecord>& records, int version = 5) {
  LiveRun run;
  LoopbackServer server(records);
  EXPECT_TRUE(server.start());
  MonitorClientOptions options = testing::options_for(server.init_endpoint());
  options.version = version;
  MonitorClient client(options, timeline_sink(run.timeline));
  EXPECT_TRUE(client.start());
  EXPECT_TRUE(server.wait_for_sent(records.size(), 60s));
  EXPECT_TRUE(wait_until([&] { return client.status().datagrams >= records.size(); }, 60s))
      << "client got " << client.status().datagrams << " of " << records.size();
  client.stop();
  run.status = client.status();
  run.replies = client.take_replies();
  run.sent = server.received();
  return run;
}

void expect_same_timeline(const Timeline& live, const Timeline& file) {
  ASSERT_EQ(live.size(), file.size());
  for (std::size_t i = 0; i < file.size(); ++i) {
    ASSERT_EQ(live.key(i), file.key(i)) << "show " << i;
    ASSERT_EQ(live.world(i), file.world(i)) << "show " << i << " cycle " << file.key(i).cycle;
  }
  EXPECT_EQ(live.params(), file.params());
  EXPECT_EQ(live.messages(), file.messages());
  EXPECT_EQ(live.play_mode_changes(), file.play_mode_changes());
  EXPECT_EQ(live.score_changes(), file.score_changes());
  EXPECT_EQ(live.player_type_changes(), file.player_type_changes());
}

// Loaded once per process: game1 is played by two tests and takes a while to gunzip.
std::optional<std::vector<CaptureRecord>> load_records(const std::string& name) {
  static std::map<std::string, std::vector<CaptureRecord>> cache;
  if (const auto it = cache.find(name); it != cache.end()) return it->second;
  const auto path = fixture_path(name);
  if (!path) return std::nullopt;
  CaptureLoad load = load_capture(*path);
  EXPECT_FALSE(load.error) << *load.error;
  return cache[name] = std::move(load.records);
}

class TextCapturePlayback : public ::testing::TestWithParam<const char*> {};

TEST_P(TextCapturePlayback, LiveTimelineEqualsTheCaptureDecodedStraight) {
  const std::string name = std::string(GetParam()) + ".bin.gz";
  const auto records = load_records(name);
  if (!records) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR";
  const auto reference = decode_straight(*records);
  ASSERT_GT(reference->size(), 0u);

  const LiveRun run = play_live(*records);
  EXPECT_EQ(run.status.datagrams, records->size());
  EXPECT_EQ(run.status.sink_errors, 0u) << run.status.last_error;
  EXPECT_EQ(run.status.ignored, 0u);
  expect_same_timeline(*run.timeline, *reference);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, TextCapturePlayback,
                         ::testing::Values("game1_monitor_v5", "game2_monitor_v4",
                                           "game3_commands_monitor_v3",
                                           "game4_nocoach_commands_monitor_v5",
                                           "nogame_mixed_monitor_v3", "nogame_mixed_monitor_v4",
                                           "nogame_mixed_monitor_v5", "nogame_commands_monitor_v5",
                                           "nogame_compression0_monitor_v5"));

// A client that asks for (dispinit version 1|2) gets the binary v1/v2 capture of game1
// and ends with the timeline decoded straight from it.
struct BinaryCapture {
  const char* name;
  int version;
};
void PrintTo(const BinaryCapture& c, std::ostream* os) { *os << c.name; }

class BinaryCapturePlayback : public ::testing::TestWithParam<BinaryCapture> {};

TEST_P(BinaryCapturePlayback, LiveTimelineEqualsTheCaptureDecodedStraight) {
  const BinaryCapture capture = GetParam();
  const std::string name = std::string(capture.name) + ".bin.gz";
  const auto records = load_records(name);
  if (!records) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR";
  const auto reference = decode_straight(*records);
  ASSERT_EQ(reference->size(), 410u);

  const LiveRun run = play_live(*records, capture.version);
  EXPECT_EQ(run.status.datagrams, records->size());
  EXPECT_EQ(run.status.sink_errors, 0u) << run.status.last_error;
  EXPECT_EQ(run.status.ignored, 0u);
  EXPECT_GT(run.status.interval_ms, 0.0);  // binary shows count as shows
  ASSERT_FALSE(run.sent.empty());
  EXPECT_EQ(run.sent.front().text, "(dispinit version " + std::to_string(capture.version) + ")" + '\0');
  expect_same_timeline(*run.timeline, *reference);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BinaryCapturePlayback,
                         ::testing::Values(BinaryCapture{"game1_monitor_v1_first300", 1},
                                           BinaryCapture{"game1_monitor_v2_first300", 2}));

// A v1/v2 monitor gets its command replies as binary msgs: the client surfaces them like
// the text ones. No capture holds one, so this one is the v1 capture's last show datagram
// with its mode set to MSG_MODE and a reply written where msginfo_t lies (doc §3.1).
TEST(BinaryCapturePlaybackReplies, ABinaryMsgReplyIsSurfaced) {
  auto records = load_records("game1_monitor_v1_first300.bin.gz");
  if (!records) GTEST_SKIP() << "fixture game1_monitor_v1_first300 not found under FIELDLENS_FIXTURES_DIR";
  CaptureRecord reply = records->back();
  const std::string text = "(error illegal_command_form)";
  std::fill(reply.bytes.begin(), reply.bytes.end(), '\0');
  reply.bytes[1] = 2;  // MSG_MODE
  reply.bytes[3] = 1;  // MSG_BOARD
  std::copy(text.begin(), text.end(), reply.bytes.begin() + 4);
  reply.tok = "bin:2";
  records->push_back(reply);
  const LiveRun run = play_live(*records, 1);
  EXPECT_EQ(run.status.sink_errors, 0u) << run.status.last_error;
  // Besides the init port's bare error for a dispinit re-sent to a slow server, if any.
  std::vector<ServerReply> replies;
  std::copy_if(run.replies.begin(), run.replies.end(), std::back_inserter(replies),
               [](auto& r) { return r.text != "(error only_init_allowed_on_init_port)"; });
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].kind, ServerReply::Kind::Error);
  EXPECT_EQ(replies[0].text, text);
  EXPECT_EQ(run.timeline->messages().size(), 1u);
}

// The decoders read no JSON: its datagrams are counted as rejected, with a message, and
// nothing lands in the timeline; the client keeps running.
class UnsupportedCapturePlayback : public ::testing::TestWithParam<const char*> {};

TEST_P(UnsupportedCapturePlayback, ReportedAsUnsupportedCleanly) {
  const std::string name = std::string(GetParam()) + ".bin.gz";
  const auto records = load_records(name);
  if (!records) GTEST_SKIP() << "fixture " << name << " not found under FIELDLENS_FIXTURES_DIR";
  const LiveRun run = play_live(*records);
  EXPECT_EQ(run.status.datagrams, records->size());
  EXPECT_EQ(run.status.sink_errors, records->size());
  EXPECT_FALSE(run.status.last_error.empty());
  EXPECT_EQ(run.timeline->size(), 0u);
  EXPECT_EQ(run.status.connects, 1u);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, UnsupportedCapturePlayback, ::testing::Values("nogame_monitor_json"));

// The same match seen by a live monitor and written by the server to its log: at every
// (cycle, sub_step) both have, the ball and all 22 players stand at the same place.
void expect_positions_agree(const Timeline& live, const Timeline& log, std::size_t min_common) {
  std::size_t common = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const ShowKey key = log.key(i);
    const auto j = live.index_of(key.cycle, key.sub_step);
    if (!j) continue;
    ++common;
    const model::WorldState a = live.world(*j), b = log.world(i);
    ASSERT_EQ(a.ball.position, b.ball.position) << "cycle " << key.cycle << "." << key.sub_step;
    for (std::size_t p = 0; p < a.players.size(); ++p)
      ASSERT_EQ(a.players[p].position, b.players[p].position)
          << "cycle " << key.cycle << "." << key.sub_step << " slot " << p;
  }
  EXPECT_GE(common, min_common);
}

struct PairedGame {
  const char* capture;
  const char* log;
  std::size_t min_common;  // every show of the log (the log skips before_kick_off)
};
void PrintTo(const PairedGame& game, std::ostream* os) { *os << game.capture << " + " << game.log; }

class PairedCaptureAndLog : public ::testing::TestWithParam<PairedGame> {};

TEST_P(PairedCaptureAndLog, AgreeOnEveryPositionAtEveryCommonCycle) {
  const PairedGame game = GetParam();
  const auto records = load_records(std::string(game.capture) + ".bin.gz");
  const auto log_path = fixture_path(game.log);
  if (!records || !log_path) GTEST_SKIP() << "fixtures " << game.capture << " / " << game.log
                                          << " not found under FIELDLENS_FIXTURES_DIR";
  const LoadResult log = load_rcg_file(*log_path);
  ASSERT_FALSE(log.error) << log.error->message;
  const LiveRun run = play_live(*records);
  expect_positions_agree(*run.timeline, *log.timeline, game.min_common);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, PairedCaptureAndLog,
    ::testing::Values(PairedGame{"game1_monitor_v5", "game1_v6.rcg.gz", 8927},
                      PairedGame{"game4_nocoach_commands_monitor_v5", "game4_short_v6.rcg.gz", 199}),
    [](const ::testing::TestParamInfo<PairedGame>& info) {
      return std::string(info.param.capture).substr(0, 5);  // "game1", "game4"
    });

}  // namespace
}  // namespace monitor

namespace monitor {
namespace {

// Untrusted datagrams: random bytes, cut shows, fake zlib headers and oversized junk
// interleaved with a real game. The client survives, counts them, and its timeline still
// equals the straight decode of the same sequence (the valid records, in order).
TEST(HostileDatagrams, ClientSurvivesAndKeepsWhatWasValid) {
  const auto records = load_records("game4_nocoach_commands_monitor_v5.bin.gz");
  if (!records) GTEST_SKIP() << "fixture game4_nocoach_commands_monitor_v5 not found";
  std::vector<CaptureRecord> mixed;
  std::uint32_t seed = 12345;
  auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
  std::size_t junk = 0;
  for (std::size_t i = 0; i < records->size(); ++i) {
    mixed.push_back((*records)[i]);
    if (i < 20 || i % 7 != 0) continue;
    CaptureRecord bad;
    switch (i % 4) {
      case 0:  // random bytes
        for (std::uint32_t n = next() % 600 + 1; n > 0; --n) bad.bytes.push_back(static_cast<char>(next() >> 24));
        break;
      case 1:  // a real show cut short
        bad.bytes = (*records)[i].bytes.substr(0, (*records)[i].bytes.size() / 2);
        break;
      case 2:  // a zlib header followed by garbage
        bad.bytes = std::string("\x78\x5e", 2) + std::string(100, '\x55');
        break;
      default:  // unbalanced parentheses and a NUL in the middle
        bad.bytes = std::string("(show 12 ((b) 1 2\0 3 4)))))", 27);
    }
    mixed.push_back(std::move(bad));
    ++junk;
  }
  const auto reference = decode_straight(mixed);
  const LiveRun run = play_live(mixed);
  EXPECT_EQ(run.status.datagrams, mixed.size());
  EXPECT_GE(run.status.sink_errors, junk / 2);  // random bytes may happen to be ignorable
  EXPECT_FALSE(run.status.last_error.empty());
  expect_same_timeline(*run.timeline, *reference);
  EXPECT_GE(run.timeline->size(), 299u);  // every real show
}

}  // namespace
}  // namespace monitor
