// The binary monitor protocols on real bytes: game1's v1 and v2 captures (first 300
// cycles) were recorded at the same time as its v5 capture, so at every common show the
// three must describe the same world, each within its own quantisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "monitor/binary_monitor.h"
#include "monitor/message_decoder.h"
#include "monitor/timeline.h"
#include "tests/monitor/test_rcg_util.h"

namespace monitor {
namespace {

constexpr const char* kV1 = "game1_monitor_v1_first300.bin.gz";
constexpr const char* kV2 = "game1_monitor_v2_first300.bin.gz";
constexpr const char* kV5 = "game1_monitor_v5.bin.gz";
constexpr std::size_t kShows = 410;  // fixtures README: 410 shows, up to cycle 300

struct Decoded {
  Timeline timeline;
  std::map<DecodeOutcome::Kind, int> kinds;
  std::vector<std::string> errors;
};

void decode_into(const std::vector<std::string>& datagrams, Decoded& out, int last_cycle = -1) {
  for (const std::string& d : datagrams) {
    if (last_cycle >= 0 && !out.timeline.empty() &&
        out.timeline.key(out.timeline.size() - 1).cycle > last_cycle)
      break;
    const DecodeOutcome o = apply_datagram(d, out.timeline);
    ++out.kinds[o.kind];
    if (o.kind == DecodeOutcome::Error) out.errors.push_back(o.detail);
  }
}

// The first records of a capture ([uint32 LE length][bytes], gzip'd), read only as far as
// `max_bytes` of unpacked data: the v5 capture is 30 MB, the binary ones cover its first 2.
std::vector<std::string> first_datagrams(const std::string& name, std::size_t max_bytes) {
  std::vector<std::string> out;
  gzFile f = gzopen(test::fixture_path(name).c_str(), "rb");
  if (f == nullptr) return out;
  std::string raw(max_bytes, '\0');
  const int n = gzread(f, raw.data(), static_cast<unsigned>(raw.size()));
  gzclose(f);
  raw.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  for (std::size_t at = 0; at + 4 <= raw.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    if (at + 4 + len > raw.size()) break;
    out.emplace_back(raw.substr(at + 4, len));
    at += 4 + len;
  }
  return out;
}

// The captures, decoded once per process (v5 only up to the cycles the others have).
const Decoded& decoded(const char* name) {
  static std::map<std::string, std::unique_ptr<Decoded>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Decoded>();
    if (std::string(name) == kV5) decode_into(first_datagrams(name, 4 << 20), *slot, 300);
    else decode_into(test::capture_datagrams(name), *slot);
  }
  return *slot;
}

// Half a step of each side's quantisation, plus a hair for the double arithmetic.
double tolerance(double a_step, double b_step) { return a_step / 2 + b_step / 2 + 1e-9; }
// The v5 text: positions quantised to 0.0001, angles to 0.001 degree.
constexpr double kTextPos = 1e-4, kTextDeg = 1e-3;
constexpr double kV2Deg = 180.0 / std::numbers::pi / 65536;  // one v2 angle step in degrees

double angle_diff(double a, double b) { return std::remainder(a - b, 360.0); }
// Half a unit in the 6th significant digit: stamina etc. print with 6 digits.
double six_digits(double v) {
  return v == 0 ? 0 : 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(v))) - 5);
}

TEST(BinaryMonitor, BothCapturesDecodeCompletely) {
  FIELDLENS_REQUIRE_FIXTURE(kV1);
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const Decoded& v1 = decoded(kV1);
  EXPECT_TRUE(v1.errors.empty()) << v1.errors.front();
  EXPECT_EQ(v1.kinds.at(DecodeOutcome::Show), static_cast<int>(kShows));
  EXPECT_EQ(v1.timeline.size(), kShows);
  EXPECT_EQ(v1.timeline.key(kShows - 1).cycle, 300);

  const Decoded& v2 = decoded(kV2);
  EXPECT_TRUE(v2.errors.empty()) << v2.errors.front();
  EXPECT_EQ(v2.kinds.at(DecodeOutcome::Show), static_cast<int>(kShows));
  EXPECT_EQ(v2.kinds.at(DecodeOutcome::Params), 2);
  EXPECT_EQ(v2.kinds.at(DecodeOutcome::PlayerType), 18);
  EXPECT_EQ(v2.timeline.params().player_types.size(), 18u);
  EXPECT_TRUE(v2.timeline.params().has_server && v2.timeline.params().has_player);
}

// Players and ball of `bin` at every show agree with the v5 stream's show of the same
// (cycle, sub-step); play mode and teams are equal.
void expect_agrees_with_v5(const Timeline& bin, int version) {
  const Timeline& v5 = decoded(kV5).timeline;
  const double pos_tol = version == 1 ? tolerance(1.0 / 16, kTextPos) : tolerance(1.0 / 65536, kTextPos);
  const double deg_tol = version == 1 ? tolerance(1.0, kTextDeg) : tolerance(kV2Deg, kTextDeg);
  std::size_t common = 0;
  for (std::size_t i = 0; i < bin.size(); ++i) {
    const ShowKey key = bin.key(i);
    const auto j = v5.index_of(key.cycle, key.sub_step);
    ASSERT_TRUE(j) << "the v5 stream has no show " << key.cycle << "." << key.sub_step;
    ++common;
    const model::WorldState a = bin.world(i), b = v5.world(*j);
    const std::string at = "show " + std::to_string(key.cycle) + "." + std::to_string(key.sub_step);
    ASSERT_EQ(a.play_mode, b.play_mode) << at;
    ASSERT_EQ(a.teams, b.teams) << at;
    EXPECT_NEAR(a.ball.position.x(), b.ball.position.x(), pos_tol) << at;
    EXPECT_NEAR(a.ball.position.y(), b.ball.position.y(), pos_tol) << at;
    if (version == 2) {
      EXPECT_NEAR(a.ball.velocity.x(), b.ball.velocity.x(), pos_tol) << at;
      EXPECT_NEAR(a.ball.velocity.y(), b.ball.velocity.y(), pos_tol) << at;
    }
    for (std::size_t p = 0; p < a.players.size(); ++p) {
      const model::Player& pa = a.players[p];
      const model::Player& pb = b.players[p];
      const std::string who = at + " slot " + std::to_string(p);
      ASSERT_EQ(pa.side, pb.side) << who;
      ASSERT_EQ(pa.unum, pb.unum) << who;
      EXPECT_EQ(pa.state, pb.state & 0xFFFF) << who;  // a short on the wire
      EXPECT_NEAR(pa.position.x(), pb.position.x(), pos_tol) << who;
      EXPECT_NEAR(pa.position.y(), pb.position.y(), pos_tol) << who;
      EXPECT_NEAR(angle_diff(pa.body_deg, pb.body_deg), 0.0, deg_tol) << who;
      if (version == 1) continue;
      EXPECT_EQ(pa.type_id, pb.type_id) << who;
      EXPECT_NEAR(pa.velocity.x(), pb.velocity.x(), pos_tol) << who;
      EXPECT_NEAR(pa.velocity.y(), pb.velocity.y(), pos_tol) << who;
      EXPECT_NEAR(angle_diff(pa.neck_deg, pb.neck_deg), 0.0, deg_tol) << who;
      EXPECT_NEAR(pa.view_width_deg, pb.view_width_deg, deg_tol) << who;
      EXPECT_EQ(pa.view_high, pb.view_high) << who;
      EXPECT_NEAR(pa.stamina, pb.stamina, 0.5 / 65536 + six_digits(pb.stamina)) << who;
      EXPECT_NEAR(pa.effort, pb.effort, 0.5 / 65536 + six_digits(pb.effort)) << who;
      EXPECT_NEAR(pa.recovery, pb.recovery, 0.5 / 65536 + six_digits(pb.recovery)) << who;
      using model::Counter;
      for (Counter c : {Counter::Kick, Counter::Dash, Counter::Turn, Counter::Say, Counter::TurnNeck,
                        Counter::Catch, Counter::Move, Counter::ChangeView}) {
        const auto k = static_cast<std::size_t>(c);
        EXPECT_EQ(pa.counters[k], pb.counters[k]) << who << " counter " << k;
      }
    }
    if (::testing::Test::HasFailure()) return;  // one show's worth of messages is enough
  }
  EXPECT_EQ(common, kShows);
  std::vector<PlayModeChange> v5_changes;  // those within the shows the capture has
  for (const PlayModeChange& c : v5.play_mode_changes())
    if (c.show_index < bin.size()) v5_changes.push_back(c);
  EXPECT_EQ(bin.play_mode_changes(), v5_changes);
  EXPECT_GE(v5_changes.size(), 2u);  // before_kick_off, kick_off_l, play_on
}

TEST(BinaryMonitor, V1AgreesWithTheV5StreamAtEveryShow) {
  FIELDLENS_REQUIRE_FIXTURE(kV1);
  FIELDLENS_REQUIRE_FIXTURE(kV5);
  expect_agrees_with_v5(decoded(kV1).timeline, 1);
}

TEST(BinaryMonitor, V2AgreesWithTheV5StreamAtEveryShow) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  FIELDLENS_REQUIRE_FIXTURE(kV5);
  expect_agrees_with_v5(decoded(kV2).timeline, 2);
}

// Each binary parameter equals the text one of the same name. The server truncates or
// rounds to 1/65536 (its roundint is off by up to a step for negatives), the text prints
// 6 significant digits: the tolerance is both.
void expect_params_match(const model::ParamSet& bin, const model::ParamSet& text, const char* what) {
  ASSERT_FALSE(bin.values.empty()) << what;
  for (const auto& [name, value] : bin.values) {
    ASSERT_TRUE(text.has(name)) << what << ": the text form has no " << name;
    const double t = text.get(name, 0);
    EXPECT_NEAR(value, t, 1.5 / 65536 + six_digits(t)) << what << " " << name;
  }
}

TEST(BinaryMonitor, V2ParametersAndPlayerTypesEqualTheV5Text) {
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  FIELDLENS_REQUIRE_FIXTURE(kV5);
  const GameParams bin = decoded(kV2).timeline.params();
  const GameParams text = decoded(kV5).timeline.params();
  expect_params_match(bin.server, text.server, "server_param");
  expect_params_match(bin.player, text.player, "player_param");
  EXPECT_GE(bin.server.values.size(), 100u);
  EXPECT_EQ(bin.player.values.size(), 29u);
  ASSERT_EQ(bin.player_types.size(), 18u);
  ASSERT_EQ(text.player_types.size(), 18u);
  for (std::size_t id = 0; id < 18; ++id) {
    EXPECT_EQ(bin.player_type_params[id].values.size(), 15u);  // id + 14 fields, as the text
    expect_params_match(bin.player_type_params[id], text.player_type_params[id], "player_type");
    EXPECT_EQ(bin.player_types[id].id, static_cast<int>(id));
    EXPECT_NEAR(bin.player_types[id].player_speed_max, text.player_types[id].player_speed_max, 1e-4);
    EXPECT_NEAR(bin.player_types[id].kickable_margin, text.player_types[id].kickable_margin, 1e-4);
  }
  EXPECT_NEAR(bin.geometry.goal_width, text.geometry.goal_width, 1.0 / 65536);
}

// Every record kind of the captures, cut at every length and with random bytes flipped:
// never a crash; a cut short of the struct is an error naming a byte and leaves the
// timeline as it was, whatever decodes reads back as appended.
TEST(BinaryMonitor, CutAndFlippedDatagramsAreRejectedCleanly) {
  FIELDLENS_REQUIRE_FIXTURE(kV1);
  FIELDLENS_REQUIRE_FIXTURE(kV2);
  const auto v1 = test::capture_datagrams(kV1);
  const auto v2 = test::capture_datagrams(kV2);
  struct Sample {
    std::string bytes;
    int version;
    std::size_t needed;  // bytes the active member needs
  };
  const std::vector<Sample> samples = {
      {v1.at(300), 1, 2 + kShowInfoV1Bytes},
      {v2.at(0), 2, 4 + kServerParamsBytes},
      {v2.at(1), 2, 4 + kPlayerParamsBytes},
      {v2.at(2), 2, 4 + kPlayerTypeBytes},
      {v2.at(300), 2, 4 + kShowInfoV2Bytes},
  };
  std::mt19937 rng(7);
  for (const Sample& s : samples) {
    for (std::size_t cut = 0; cut < s.bytes.size(); cut += (cut < s.needed + 8 ? 1 : 97)) {
      Timeline timeline;
      const DecodeOutcome o = apply_binary_datagram(std::string_view(s.bytes).substr(0, cut), s.version, timeline);
      if (cut < s.needed) {
        ASSERT_EQ(o.kind, DecodeOutcome::Error) << "cut at " << cut;
        EXPECT_NE(o.detail.find("at byte"), std::string::npos) << o.detail;
        EXPECT_EQ(timeline.size(), 0u);
        EXPECT_FALSE(timeline.params().has_server);
      } else {
        EXPECT_NE(o.kind, DecodeOutcome::Error) << "cut at " << cut << ": " << o.detail;
      }
      // By size alone, a cut datagram is not a v1 or v2 one.
      if (cut != s.bytes.size() && cut >= 2 && looks_binary(s.bytes.substr(0, cut))) {
        EXPECT_EQ(apply_datagram(s.bytes.substr(0, cut), timeline).kind, DecodeOutcome::Error);
      }
    }
    for (int round = 0; round < 300; ++round) {
      std::string bytes = s.bytes;
      for (int k = 0; k < 1 + round % 8; ++k)
        bytes[rng() % std::min(bytes.size(), s.needed + 4)] ^= static_cast<char>(1 + rng() % 255);
      Timeline timeline;
      const DecodeOutcome o = apply_binary_datagram(bytes, s.version, timeline);
      if (o.kind == DecodeOutcome::Show) {
        ASSERT_EQ(timeline.size(), 1u);
        model::WorldState direct;
        const std::string_view body = std::string_view(bytes).substr(s.version == 1 ? 2 : 4);
        ASSERT_FALSE(s.version == 1 ? decode_showinfo_v1(body, direct) : decode_showinfo_v2(body, direct));
        EXPECT_EQ(timeline.world(0), direct);
      } else if (o.kind == DecodeOutcome::Error) {
        EXPECT_EQ(timeline.size(), 0u);
        EXPECT_NE(o.detail.find("at byte"), std::string::npos) << o.detail;
      }
    }
  }
}

// No capture holds a binary msg: this one is a real v1 show datagram with its mode set to
// MSG_MODE and a board and text written where dispinfo_t's msginfo_t lies (doc §3.1).
TEST(BinaryMonitor, MsgModeGoesToTheMessagesWithTheLastShowsCycle) {
  FIELDLENS_REQUIRE_FIXTURE(kV1);
  const auto v1 = test::capture_datagrams(kV1);
  Timeline timeline;
  ASSERT_EQ(apply_datagram(v1.at(300), timeline).kind, DecodeOutcome::Show);
  std::string msg = v1.at(300);
  const std::string text = "(change_player_type l 3 5)";
  msg[0] = 0, msg[1] = 2;  // MSG_MODE
  msg[2] = 0, msg[3] = 1;  // MSG_BOARD
  std::fill(msg.begin() + 4, msg.end(), '\0');
  std::copy(text.begin(), text.end(), msg.begin() + 4);
  ASSERT_EQ(binary_msg_text(msg), std::optional<std::string_view>(text));
  ASSERT_EQ(apply_datagram(msg, timeline).kind, DecodeOutcome::Message);
  const int cycle = timeline.key(0).cycle;
  ASSERT_EQ(timeline.messages().size(), 1u);
  EXPECT_EQ(timeline.messages()[0], (ServerMessage{cycle, 1, text, 1}));
  ASSERT_EQ(timeline.player_type_changes().size(), 1u);
  EXPECT_EQ(timeline.player_type_changes()[0].type_id, 5);
  // A v2-only member in a v1 datagram is refused.
  msg[1] = 8;
  EXPECT_EQ(apply_datagram(msg, timeline).kind, DecodeOutcome::Error);
}

}  // namespace
}  // namespace monitor
