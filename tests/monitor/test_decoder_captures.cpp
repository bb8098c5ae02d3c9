// Every text monitor capture (real server bytes) decodes through apply_datagram, and
// the v5 monitor stream of game1 agrees with game1's own log at every common show.
#include <gtest/gtest.h>

#include <map>

#include "monitor/message_decoder.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

struct CaptureCounts {
  int shows = 0, msgs = 0, params = 0, types = 0, replies = 0, ignored = 0, compressed = 0;
};

CaptureCounts apply_capture(const std::string& name, Timeline& timeline) {
  CaptureCounts n;
  bool compressed = false;
  int index = 0;
  for (const std::string& raw : test::capture_datagrams(name)) {
    std::string text = raw;
    // After (ok compression N) every datagram is its own zlib stream (header 78 xx).
    if (compressed || (raw.size() >= 2 && static_cast<unsigned char>(raw[0]) == 0x78)) {
      const auto inflated = test::inflate_datagram(raw);
      if (inflated) {
        text = *inflated;
        ++n.compressed;
      }
    }
    const DecodeOutcome out = apply_datagram(text, timeline);
    EXPECT_NE(out.kind, DecodeOutcome::Error)
        << name << " datagram " << index << ": " << out.detail << "\n"
        << text.substr(0, 200);
    switch (out.kind) {
      case DecodeOutcome::Show: ++n.shows; break;
      case DecodeOutcome::Message:
        ++n.msgs;
        if (text.find("(ok compression") != std::string::npos) compressed = true;
        break;
      case DecodeOutcome::Params: ++n.params; break;
      case DecodeOutcome::PlayerType: ++n.types; break;
      case DecodeOutcome::Reply: ++n.replies; break;
      default: ++n.ignored; break;
    }
    ++index;
  }
  return n;
}

TEST(DecoderCaptures, MixedV3V4V5ShowsAllDecodeWhateverVersionWasAsked) {
  for (const char* name : {"nogame_mixed_monitor_v3.bin.gz", "nogame_mixed_monitor_v4.bin.gz",
                           "nogame_mixed_monitor_v5.bin.gz"}) {
    FIELDLENS_REQUIRE_FIXTURE(name);
    Timeline t;
    const CaptureCounts n = apply_capture(name, t);
    EXPECT_EQ(n.shows, 30) << name;
    EXPECT_EQ(n.params, 2) << name;
    EXPECT_EQ(n.types, 18) << name;
    ASSERT_EQ(t.size(), 30u);
    // Before anyone connects the slots are parked at (-3n, -37) / (3n, -37), state 0.
    const model::WorldState w = t.world(0);
    EXPECT_EQ(w.cycle, 0);
    EXPECT_EQ(w.play_mode, model::PlayMode::BeforeKickOff);
    for (int u = 1; u <= 11; ++u) {
      EXPECT_EQ(w.player(model::Side::Left, u).position, model::Vec2(-3.0 * u, -37)) << name;
      EXPECT_EQ(w.player(model::Side::Right, u).position, model::Vec2(3.0 * u, -37)) << name;
      EXPECT_EQ(w.player(model::Side::Left, u).state, 0u);
    }
    // The three forms differ in what they carry: v3 has no capacity.
    bool saw_v3 = false, saw_v4plus = false;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double cap = t.world(i).players[0].stamina_capacity;
      (cap < 0 ? saw_v3 : saw_v4plus) = true;
      if (cap >= 0) {
        EXPECT_EQ(cap, 130600);
      }
    }
    EXPECT_TRUE(saw_v3 && saw_v4plus) << name << ": expected a mix of forms (server bug §4.2)";
  }
}

TEST(DecoderCaptures, Game1MonitorV5Decodes9316Shows) {
  FIELDLENS_REQUIRE_FIXTURE("game1_monitor_v5.bin.gz");
  Timeline t;
  const CaptureCounts n = apply_capture("game1_monitor_v5.bin.gz", t);
  EXPECT_EQ(n.shows, 9316);
  EXPECT_EQ(n.msgs, 6);
  EXPECT_EQ(n.types, 18);
  EXPECT_EQ(t.key(0).cycle, 0);
  EXPECT_EQ(t.key(t.size() - 1).cycle, 8000);
  EXPECT_EQ(t.player_type_changes().size(), 6u);
  const auto last = t.world(t.size() - 1);
  EXPECT_EQ(last.teams[0].name, "HeliosNorth");
  EXPECT_EQ(last.teams[0].score, 4);
  EXPECT_EQ(last.teams[1].score, 5);
  EXPECT_EQ(last.play_mode, model::PlayMode::TimeOver);
  EXPECT_EQ(t.uncompact_show_count(), 0u);
}

TEST(DecoderCaptures, Game2MonitorV4KeepsMessagesWithUnescapedQuotes) {
  FIELDLENS_REQUIRE_FIXTURE("game2_monitor_v4.bin.gz");
  Timeline t;
  const CaptureCounts n = apply_capture("game2_monitor_v4.bin.gz", t);
  EXPECT_EQ(n.shows, 9257);
  EXPECT_EQ(n.msgs, 34130);
  // A freeform coach message quotes inside the quoted text: the text runs to the last quote.
  bool found = false;
  for (const ServerMessage& m : t.messages()) {
    if (m.text.find("(freeform \"") != std::string::npos) {
      found = true;
      EXPECT_EQ(m.text.back(), ')') << m.text;
      EXPECT_NE(m.text.find("\")"), std::string::npos) << m.text;
      break;
    }
  }
  EXPECT_TRUE(found);
}

TEST(DecoderCaptures, Game3V3WithCommandRepliesAndCards) {
  FIELDLENS_REQUIRE_FIXTURE("game3_commands_monitor_v3.bin.gz");
  Timeline t;
  const CaptureCounts n = apply_capture("game3_commands_monitor_v3.bin.gz", t);
  EXPECT_EQ(n.shows, 1647);
  EXPECT_EQ(n.msgs, 5491);
  EXPECT_EQ(n.replies, 1);  // the bare (error only_init_allowed_on_init_port)
  // The yellow card: a state word with bit 0x40000 set, printed 0x40001.
  bool yellow = false, red = false;
  for (std::size_t i = 0; i < t.size() && !(yellow && red); ++i) {
    for (const model::Player& p : t.world(i).players) {
      yellow |= p.state == 0x40001u;
      red |= p.state == 0x80000u;
    }
  }
  EXPECT_TRUE(yellow);
  EXPECT_TRUE(red);
}

TEST(DecoderCaptures, OtherTextCapturesDecode) {
  for (const char* name : {"game4_nocoach_commands_monitor_v5.bin.gz", "nogame_commands_monitor_v5.bin.gz",
                           "nogame_compression0_monitor_v5.bin.gz", "game3_commands_trainer.bin.gz",
                           "game4_nocoach_commands_trainer.bin.gz"}) {
    FIELDLENS_REQUIRE_FIXTURE(name);
    Timeline t;
    apply_capture(name, t);
  }
  Timeline t;
  const CaptureCounts n = apply_capture("game4_nocoach_commands_monitor_v5.bin.gz", t);
  EXPECT_EQ(n.shows, 299);
  EXPECT_EQ(n.msgs, 12);
}

// The log skips before_kick_off and writes one show per cycle; the monitor repeats times in
// stoppages. Match by (cycle, sub_step) after dropping the monitor's before_kick_off shows.
TEST(DecoderCaptures, Game1MonitorAgreesWithTheLogAtEveryCommonShow) {
  FIELDLENS_REQUIRE_FIXTURE("game1_monitor_v5.bin.gz");
  FIELDLENS_REQUIRE_FIXTURE("game1_v6.rcg.gz");
  Timeline live;
  apply_capture("game1_monitor_v5.bin.gz", live);
  const LoadResult log = load_rcg_file(test::fixture_path("game1_v6.rcg.gz"));
  ASSERT_FALSE(log.error.has_value());
  const Timeline& t = *log.timeline;
  // Per cycle, the monitor shows that are not before_kick_off.
  std::map<int, std::vector<std::size_t>> by_cycle;
  for (std::size_t i = 0; i < live.size(); ++i) {
    const model::WorldState w = live.world(i);
    if (w.play_mode != model::PlayMode::BeforeKickOff) by_cycle[w.cycle].push_back(i);
  }
  std::size_t compared = 0;
  std::map<int, int> seen;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const model::WorldState a = t.world(i);
    const int k = seen[a.cycle]++;
    const auto it = by_cycle.find(a.cycle);
    ASSERT_NE(it, by_cycle.end()) << "cycle " << a.cycle << " missing from the monitor";
    ASSERT_LT(static_cast<std::size_t>(k), it->second.size()) << "cycle " << a.cycle;
    const model::WorldState b = live.world(it->second[static_cast<std::size_t>(k)]);
    ASSERT_EQ(a.ball.position, b.ball.position) << "cycle " << a.cycle;
    for (int s = 0; s < 22; ++s) {
      ASSERT_EQ(a.players[s].position, b.players[s].position) << "cycle " << a.cycle << " slot " << s;
      ASSERT_EQ(a.players[s].body_deg, b.players[s].body_deg) << "cycle " << a.cycle << " slot " << s;
    }
    EXPECT_EQ(a.play_mode, b.play_mode) << "cycle " << a.cycle;
    EXPECT_EQ(a.teams[0].score, b.teams[0].score) << "cycle " << a.cycle;
    ++compared;
  }
  EXPECT_EQ(compared, 8927u);
}

}  // namespace
}  // namespace monitor
