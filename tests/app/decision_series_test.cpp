// The decision strip's series: every show's entry agrees with decide_all called directly (on
// the whole game1 fixture), it grows as a timeline grows, and the strip's columns sum it up.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/scene/embedded_formations.h"
#include "app/view/decision_strip.h"
#include "app/view/timeline_source.h"
#include "monitor/rcg_reader.h"
#include "scene.h"
#include "test_support.h"

namespace fieldlens {
namespace {

namespace fs = std::filesystem;
const fs::path kGame1 = fs::path(FIELDLENS_FIXTURES_DIR) / "game1_v6.rcg.gz";

view::SeriesConfig config_442_433() {
  return {{scene::embedded_formation("4-4-2").value(), scene::embedded_formation("4-3-3").value()}, {}};
}

// The entry decide_all gives directly, field by field.
void expect_entry_matches_model(const view::ShowDecision& entry, const model::WorldState& world,
                                const model::FieldGeometry& field, const model::PlayerTypes& types,
                                const view::SeriesConfig& config, std::size_t index) {
  const model::WorldDecisions d = model::decide_all(world, field, types, config.formations, config.params);
  ASSERT_EQ(entry.cycle, world.cycle) << "show " << index;
  ASSERT_EQ(entry.possession, d.possession.side) << "show " << index;
  ASSERT_EQ(entry.holder.has_value(), d.holder.has_value()) << "show " << index;
  if (!d.holder) {
    ASSERT_FALSE(entry.action) << "show " << index;
    ASSERT_TRUE(std::isnan(entry.holder_s)) << "show " << index;
    return;
  }
  ASSERT_EQ(*entry.holder, d.holder->player) << "show " << index;
  const model::OffensiveDecision& o = *d.find(d.holder->player)->offense;
  ASSERT_EQ(entry.action, o.action) << "show " << index;
  ASSERT_EQ(entry.holder_s, o.own.s) << "show " << index;
  if (o.chosen_pass) ASSERT_EQ(entry.pass_to, o.passes[*o.chosen_pass].teammate.unum) << "show " << index;
  else ASSERT_FALSE(entry.pass_to) << "show " << index;
}

TEST(DecisionSeries, EveryShowOfGame1AgreesWithDecideAll) {
  if (!fs::exists(kGame1)) GTEST_SKIP() << "fixture missing: " << kGame1;
  const monitor::LoadResult r = monitor::load_rcg_file(kGame1.string());
  ASSERT_FALSE(r.error) << r.error->message;
  const auto source = std::make_shared<view::TimelineSource>(r.timeline);
  const view::SeriesConfig config = config_442_433();
  view::DecisionSeries series(source, config);
  ASSERT_TRUE(series.wait_for(source->size(), kWaitMs));
  ASSERT_EQ(series.size(), source->size());
  const model::FieldGeometry field = source->geometry();
  const model::PlayerTypes types = source->player_types();
  std::size_t with_holder = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    expect_entry_matches_model(series[i], source->world(i), field, types, config, i);
    with_holder += series[i].holder.has_value();
  }
  EXPECT_GT(with_holder, series.size() / 2);

  // Played shots: each goal of game1 follows a shot of the scoring side within 5 s of play,
  // and the ball's course is the recording's (model::heading_into_goal on each show).
  const std::vector<std::size_t> shots = view::recorded_shot_shows(series);
  int left = 0, right = 0, goals = 0;
  for (const monitor::ScoreChange& c : r.timeline->score_changes()) {
    if (c.left.score == left && c.right.score == right) continue;
    const model::Side scorer = c.left.score > left ? model::Side::Left : model::Side::Right;
    left = c.left.score;
    right = c.right.score;
    ++goals;
    bool found = false;
    for (const std::size_t s : shots)
      found |= s < c.show_index && s + 50 >= c.show_index && series[s].ball_into_goal == scorer;
    EXPECT_TRUE(found) << "goal at cycle " << c.cycle << " without a shot just before it";
  }
  EXPECT_GT(goals, 0);
  EXPECT_GE(shots.size(), static_cast<std::size_t>(goals));
  for (std::size_t i = 0; i < series.size(); i += 97)
    EXPECT_EQ(series[i].ball_into_goal, model::heading_into_goal(source->world(i).ball, field)) << i;
}

TEST(DecisionSeries, GrowsWithALiveTimelineAndKeepsWhatItHas) {
  if (!fs::exists(kGame1)) GTEST_SKIP() << "fixture missing: " << kGame1;
  const monitor::LoadResult r = monitor::load_rcg_file(kGame1.string());
  ASSERT_FALSE(r.error) << r.error->message;
  // A second timeline fed show by show, as the live client feeds one.
  auto live = std::make_shared<monitor::Timeline>();
  live->set_params(r.timeline->params());
  const auto source = std::make_shared<view::TimelineSource>(live);
  const view::SeriesConfig config = config_442_433();
  view::DecisionSeries series(source, config);
  EXPECT_EQ(series.size(), 0u);
  std::size_t fed = 0;
  for (const std::size_t target : {std::size_t{1}, std::size_t{300}, std::size_t{1500}}) {
    while (fed < target) live->append_show(r.timeline->world(1000 + fed++));
    ASSERT_TRUE(series.wait_for(target, kWaitMs));
    EXPECT_EQ(series.size(), target);  // only shows the timeline has
  }
  const model::FieldGeometry field = source->geometry();
  const model::PlayerTypes types = source->player_types();
  for (std::size_t i = 0; i < series.size(); ++i)
    expect_entry_matches_model(series[i], live->world(i), field, types, config, i);
}

TEST(DecisionSeries, EachShowGetsTheEntryOfItsOwnWorld) {
  // Hand-built: the holder's S rises as left 9 runs at goal; show 0 has nobody on the pitch.
  std::vector<model::WorldState> worlds(1);
  for (int i = 0; i < 20; ++i) {
    model::WorldState w = testing::attack_scene(200 + i);
    w.player(model::Side::Left, 9).position = {10.0 + 2.0 * i, 2};
    w.ball.position = {10.6 + 2.0 * i, 2};
    worlds.push_back(w);
  }
  const auto source = std::make_shared<view::WorldListSource>(worlds, model::FieldGeometry{}, testing::three_types());
  const view::SeriesConfig config = config_442_433();
  view::DecisionSeries series(source, config);
  ASSERT_TRUE(series.wait_for(source->size(), kWaitMs));
  EXPECT_FALSE(series[0].possession);
  EXPECT_EQ(view::describe(series[0]), "no possession");
  for (std::size_t i = 1; i < series.size(); ++i) {
    expect_entry_matches_model(series[i], worlds[i], {}, testing::three_types(), config, i);
    EXPECT_EQ(series[i].holder, (model::PlayerRef{model::Side::Left, 9})) << i;
  }
  EXPECT_GT(series[20].holder_s, series[1].holder_s);
}

TEST(DecisionSeries, AHeldSeriesComputesNothingUntilResumed) {
  // The window holds its strip's series while a log loads (launch time), then resumes it.
  std::vector<model::WorldState> worlds;
  for (int i = 0; i < 30; ++i) worlds.push_back(testing::attack_scene(400 + i));
  const auto source = std::make_shared<view::WorldListSource>(worlds, model::FieldGeometry{}, testing::three_types());
  const view::SeriesConfig config = config_442_433();
  view::DecisionSeries series(source, config, /*held=*/true);
  EXPECT_TRUE(series.held());
  EXPECT_FALSE(series.wait_for(1, 100));  // an unheld one has the 30 shows in well under 1 ms
  EXPECT_EQ(series.size(), 0u);
  series.resume();
  EXPECT_FALSE(series.held());
  ASSERT_TRUE(series.wait_for(source->size(), kWaitMs));
  for (std::size_t i = 0; i < series.size(); ++i)
    expect_entry_matches_model(series[i], worlds[i], {}, testing::three_types(), config, i);
  { view::DecisionSeries never_resumed(source, config, /*held=*/true); }  // its destructor must not hang
}

class DecisionStrip : public ::testing::Test {
 protected:
  void SetUp() override {
    // Runs of 10 shows: left 9 far from goal (no shot), then on the goal line, unmarked (S over
    // the 0.6 threshold: shoots; tests/scenes/shoot_goal_line.json is the same shot).
    for (int i = 0; i < 40; ++i) {
      model::WorldState w = testing::attack_scene(300 + i);
      const bool close = (i / 10) % 2 == 1;
      w.player(model::Side::Left, 9).position = close ? model::Vec2{52, 0} : model::Vec2{-20, 25};
      w.player(model::Side::Right, 1).position = {44, 12};
      w.ball.position = w.player(model::Side::Left, 9).position + model::Vec2{-0.3, 0};
      worlds_.push_back(w);
    }
    source_ = std::make_shared<view::WorldListSource>(worlds_, model::FieldGeometry{}, testing::three_types());
    series_ = std::make_unique<view::DecisionSeries>(source_, config_442_433());
    ASSERT_TRUE(series_->wait_for(source_->size(), kWaitMs));
  }
  std::vector<model::WorldState> worlds_;
  std::shared_ptr<view::WorldListSource> source_;
  std::unique_ptr<view::DecisionSeries> series_;
};

TEST_F(DecisionStrip, OneColumnPerShowCopiesEachEntry) {
  const auto cols = view::strip_columns(*series_, source_->size(), 40);
  ASSERT_EQ(cols.size(), 40u);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const view::ShowDecision& d = (*series_)[i];
    EXPECT_TRUE(cols[i].computed);
    EXPECT_EQ(cols[i].possession, d.possession) << i;
    EXPECT_EQ(cols[i].action, d.action) << i;
    EXPECT_EQ(cols[i].max_s, d.holder_s) << i;
  }
  // The close shows shoot (S over the threshold); a run of shots is marked once, at its start.
  ASSERT_EQ((*series_)[10].action, model::OffensiveAction::Shoot);
  ASSERT_NE((*series_)[0].action, model::OffensiveAction::Shoot);
  EXPECT_EQ(view::shot_shows(*series_), (std::vector<std::size_t>{10, 30}));
  EXPECT_TRUE(cols[10].shot);
  EXPECT_FALSE(cols[11].shot);
  EXPECT_TRUE(cols[30].shot);
}

TEST_F(DecisionStrip, AWideColumnKeepsTheMostTellingDecisionAndTheHighestS) {
  const auto cols = view::strip_columns(*series_, source_->size(), 2);  // shows 0..19 | 20..39
  ASSERT_EQ(cols.size(), 2u);
  double max_s = 0;
  for (std::size_t i = 0; i < 20; ++i) max_s = std::max(max_s, (*series_)[i].holder_s);
  EXPECT_EQ(cols[0].action, model::OffensiveAction::Shoot);
  EXPECT_EQ(cols[0].max_s, max_s);
  EXPECT_EQ(cols[0].possession, model::Side::Left);
  EXPECT_TRUE(cols[0].shot);
}

TEST_F(DecisionStrip, ColumnsPastTheComputedShowsStayEmpty) {
  // A bar for twice the shows the series has: the right half is not computed yet.
  const auto cols = view::strip_columns(*series_, 2 * source_->size(), 80);
  EXPECT_TRUE(cols[0].computed);
  EXPECT_FALSE(cols[79].computed);
  EXPECT_TRUE(std::isnan(cols[79].max_s));
}

TEST_F(DecisionStrip, HoverSaysCycleHolderDecisionAndS) {
  char expected[96];
  // Show 10: the ball (0.8 m a cycle, 0.8 m from the line) rolls into the right side's goal.
  std::snprintf(expected, sizeof expected, "cycle 310  l9 shoot  S %.3f  ball heading into r's goal",
                (*series_)[10].holder_s);
  EXPECT_EQ(view::strip_hover_text(*series_, *source_, 10), expected);
  std::snprintf(expected, sizeof expected, "cycle 300  l9 %s  S %.3f", view::describe((*series_)[0]).c_str(),
                (*series_)[0].holder_s);
  EXPECT_EQ(view::strip_hover_text(*series_, *source_, 0), expected);
  EXPECT_EQ(view::recorded_shot_shows(*series_), (std::vector<std::size_t>{10, 30}));
  EXPECT_EQ(view::strip_hover_text(*series_, *source_, 99), "cycle 0  (decision not computed yet)");
}

}  // namespace
}  // namespace fieldlens
