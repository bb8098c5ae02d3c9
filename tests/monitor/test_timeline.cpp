// The timeline: exact compact storage, lookup by index and (cycle, sub_step), side tables,
// one writer with concurrent readers.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "monitor/message_decoder.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

model::WorldState sample_world(int cycle) {
  model::WorldState w;
  w.cycle = cycle;
  w.play_mode = model::PlayMode::PlayOn;
  w.teams = {model::Team{std::string(1, 'L'), 0, std::nullopt},
             model::Team{std::string(1, 'R'), 0, std::nullopt}};
  w.ball.position = model::Vec2(1.2345, -0.0001);
  w.ball.velocity = model::Vec2(-0.0, 2.5);
  for (model::Player& p : w.players) {
    p.state = model::player_state::kStand;
    p.position = model::Vec2(cycle / 1e4, -37);
    p.stamina = 7999.53;
    p.effort = 0.84315;
    p.recovery = 0.999999;
    p.stamina_capacity = 130555;
    p.counters[0] = cycle;
  }
  return w;
}

TEST(Timeline, StoresShowsExactlyAndCompactly) {
  Timeline t;
  model::WorldState w = sample_world(5);
  w.players[3].point_to = model::Vec2(10.5, -3.25);
  w.players[4].attention_to = model::PlayerRef{model::Side::Right, 11};
  w.players[5].view_high = false;
  w.players[5].view_width_deg = 60;
  w.players[6].focus_dist = 12.3456;
  w.players[6].focus_dir_deg = -45.001;
  w.players[7].body_deg = 720;  // dispplayer does not normalise
  w.players[8].state = 0x40001;
  t.append_show(w);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.world(0), w);
  EXPECT_TRUE(std::signbit(t.world(0).ball.velocity.x()));
  EXPECT_EQ(t.uncompact_show_count(), 0u);
  EXPECT_THROW(t.world(1), std::out_of_range);
}

TEST(Timeline, ValuesOutsideTheEncodingsAreKeptWhole) {
  Timeline t;
  model::WorldState w = sample_world(1);
  w.players[0].position = model::Vec2(1.0 / 3.0, 2000.0);  // not on the 0.0001 grid, far out
  w.players[1].counters[2] = -5;
  t.append_show(w);
  t.append_show(sample_world(2));
  EXPECT_EQ(t.world(0), w);
  EXPECT_EQ(t.world(1), sample_world(2));
  EXPECT_EQ(t.uncompact_show_count(), 1u);
}

TEST(Timeline, CountersThatJumpStillRoundTrip) {
  Timeline t;
  for (int i = 0; i < 600; ++i) {
    model::WorldState w = sample_world(i);
    w.players[2].counters[5] = i < 300 ? i : i + 5000;  // a jump, like half time
    t.append_show(w);
  }
  for (int i = 0; i < 600; i += 13) {
    model::WorldState w = sample_world(i);
    w.players[2].counters[5] = i < 300 ? i : i + 5000;
    ASSERT_EQ(t.world(static_cast<std::size_t>(i)), w);
  }
  EXPECT_EQ(t.uncompact_show_count(), 0u);
}

TEST(Timeline, StoppagesRepeatACycleWithIncreasingSubSteps) {
  Timeline t;
  for (int c : {0, 0, 0, 1, 2, 2, 3}) t.append_show(sample_world(c));
  EXPECT_EQ(t.key(0), (ShowKey{0, 0}));
  EXPECT_EQ(t.key(2), (ShowKey{0, 2}));
  EXPECT_EQ(t.key(5), (ShowKey{2, 1}));
  EXPECT_EQ(t.index_of(2, 1), 5u);
  EXPECT_EQ(t.index_of(0, 2), 2u);
  EXPECT_FALSE(t.index_of(2, 2));
  EXPECT_FALSE(t.index_of(7));
  EXPECT_EQ(t.index_at_or_after(2), 4u);
  EXPECT_EQ(t.index_at_or_after(-5), 0u);
  EXPECT_EQ(t.index_at_or_after(4), t.size());
}

TEST(Timeline, PlayModeAndScoreChangesFromShowsAndLogLines) {
  Timeline t;
  t.note_play_mode(1, model::PlayMode::KickOff_Left);
  model::Team l{"L", 0, {}}, r{"R", 0, {}};
  t.note_teams(1, l, r);
  t.note_teams(1, l, r);  // no change, no entry
  model::WorldState w = sample_world(1);
  w.play_mode = t.current_play_mode();
  w.teams = t.current_teams();
  t.append_show(w);
  w.cycle = 2;
  w.play_mode = model::PlayMode::AfterGoal_Left;
  w.teams[0].score = 1;
  t.append_show(w);  // a monitor show: its own pm/tm
  const auto modes = t.play_mode_changes();
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_EQ(modes[0], (PlayModeChange{0, 1, model::PlayMode::KickOff_Left}));
  EXPECT_EQ(modes[1], (PlayModeChange{1, 2, model::PlayMode::AfterGoal_Left}));
  const auto scores = t.score_changes();
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[1].show_index, 1u);
  EXPECT_EQ(scores[1].left.score, 1);
}

TEST(Timeline, ChangePlayerTypeMessagesAreKept) {
  Timeline t;
  EXPECT_EQ(apply_datagram(std::string("(msg 0 1 \"(change_player_type l 3 5)\")\0", 39), t).kind,
            DecodeOutcome::Message);
  EXPECT_EQ(apply_datagram("(msg 0 1 \"(change_player_type r 1 goalie)\")", t).kind, DecodeOutcome::Message);
  const auto changes = t.player_type_changes();
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].side, model::Side::Left);
  EXPECT_EQ(changes[0].unum, 3);
  EXPECT_EQ(changes[0].type_id, 5);
  EXPECT_TRUE(changes[1].goalie);
  EXPECT_EQ(changes[1].side, model::Side::Right);
  EXPECT_EQ(t.messages().size(), 2u);
  EXPECT_EQ(t.messages_from(1).size(), 1u);
}

// One writer (the "network thread") appends a real game while readers read: every show a
// reader can see is complete and equal to what was appended.
TEST(Timeline, ReadersNeverSeeATornShowWhileTheWriterAppends) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const LoadResult source = load_rcg_file(test::fixture_path("game4_short_v6.rcg.gz"));
  ASSERT_FALSE(source.error.has_value());
  std::vector<model::WorldState> worlds;
  for (std::size_t i = 0; i < source.timeline->size(); ++i) worlds.push_back(source.timeline->world(i));
  Timeline live;
  std::atomic<bool> done{false};
  std::atomic<long> mismatches{0}, reads{0};
  std::vector<std::thread> readers;
  for (int k = 0; k < 2; ++k) {
    readers.emplace_back([&] {
      while (!done.load()) {
        const std::size_t n = live.size();
        if (n == 0) continue;
        const std::size_t i = (n - 1) - (reads.load() % n);
        if (!(live.world(i) == worlds[i % worlds.size()])) ++mismatches;
        live.messages();
        live.play_mode_changes();
        ++reads;
      }
    });
  }
  for (int round = 0; round < 5; ++round) {
    for (const model::WorldState& w : worlds) live.append_show(w);
    live.add_message(ServerMessage{round, 1, "round", 0});
  }
  done = true;
  for (auto& r : readers) r.join();
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(live.size(), 5 * worlds.size());
  EXPECT_EQ(live.world(live.size() - 1), worlds.back());
}

}  // namespace
}  // namespace monitor
