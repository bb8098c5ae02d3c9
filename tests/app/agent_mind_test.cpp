// The window's agent mind on the real game5_debug fixture (rcssserver 19 + helios-base, both
// teams' .log and .dcl): opening by the game's team names or the .dcl self tokens, a cycle's
// messages by level, a right-side agent's drawings turned to the server's frame, the find box's
// jumps, and the belief-error series against a direct computation. Skips without the fixture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "agentlog/log_search.h"
#include "app/view/agent_mind.h"
#include "app/view/agent_mind_loader.h"
#include "app/view/agent_search.h"
#include "app/view/belief_errors.h"
#include "app/view/timeline_source.h"
#include "monitor/rcg_reader.h"

namespace fieldlens {
namespace {

using model::PlayerRef;
using model::Side;

const std::string kDir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";
const std::string kGame = kDir + "/game5_v6.rcg.gz";

class AgentMindFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kGame)) return;
    game_ = new monitor::LoadResult(monitor::load_rcg_file(kGame));
    const model::WorldState last = game_->timeline->world(game_->timeline->size() - 1);
    teams_ = {last.teams[0].name, last.teams[1].name};
    std::string error;
    mind_ = new std::shared_ptr<const view::AgentMind>(view::load_agent_mind(kDir, teams_, error));
  }
  static void TearDownTestSuite() {
    delete mind_;
    delete game_;
    mind_ = nullptr;
    game_ = nullptr;
  }
  void SetUp() override {
    if (!game_) GTEST_SKIP() << "fixture absent: " << kGame << " (see ../shared/fixtures/README.md)";
    ASSERT_TRUE(*mind_);
  }
  const view::AgentMind& mind() const { return **mind_; }
  static std::string file(PlayerRef p, const char* ext) {
    return kDir + "/" + teams_[static_cast<std::size_t>(model::side_index(p.side))] + "-" + std::to_string(p.unum) +
           ext;
  }

  static inline monitor::LoadResult* game_ = nullptr;
  static inline std::array<std::string, 2> teams_;
  static inline std::shared_ptr<const view::AgentMind>* mind_ = nullptr;
};

TEST_F(AgentMindFixture, OpensEveryPlayerOfBothSidesByTheGamesTeamNames) {
  ASSERT_EQ(mind().players().size(), 22u);
  for (const Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= 11; ++unum) {
      const view::AgentPlayer* p = mind().player({side, unum});
      ASSERT_NE(p, nullptr) << model::side_char(side) << unum;
      EXPECT_EQ(p->team, teams_[static_cast<std::size_t>(model::side_index(side))]);
      EXPECT_TRUE(p->log);
      EXPECT_TRUE(p->has_dcl);
    }
  EXPECT_TRUE(mind().problems().empty()) << mind().problems().front();
  EXPECT_NE(mind().views(), nullptr);
}

TEST_F(AgentMindFixture, WithoutTheGameLogTheSidesComeFromTheDclSelfTokens) {
  std::string error;
  const auto mind = view::load_agent_mind(kDir, {"", ""}, error, nullptr, 2);
  ASSERT_TRUE(mind) << error;
  ASSERT_EQ(mind->players().size(), 22u);
  for (const view::AgentPlayer& p : mind->players())
    EXPECT_EQ(p.team, teams_[static_cast<std::size_t>(model::side_index(p.player.side))]);
}

TEST_F(AgentMindFixture, AFolderWithoutAgentFilesIsAClearError) {
  std::string error;
  EXPECT_FALSE(view::load_agent_mind(std::string(FIELDLENS_FIXTURES_DIR), teams_, error));
  EXPECT_NE(error.find("no agent files"), std::string::npos) << error;
  EXPECT_EQ(view::agent_folder_beside(kGame), kDir);
}

// The panel's messages: the log's lines of the cycle whose level meets the check boxes.
TEST_F(AgentMindFixture, ACyclesMessagesFollowTheLevelMask) {
  const PlayerRef l9{Side::Left, 9};
  const agentlog::DebugLog raw = agentlog::DebugLog::open(file(l9, ".log.gz"));
  const auto all = mind().cycle(l9, 150, agentlog::kAllLevels);
  ASSERT_FALSE(all.messages.empty());
  EXPECT_EQ(all.messages.size(), raw.decode_cycle(150).messages.size());
  EXPECT_TRUE(mind().cycle(l9, 150, 0).messages.empty());
  const agentlog::LevelMask team = *agentlog::parse_levels("TEAM");
  const auto only = mind().cycle(l9, 150, team);
  std::size_t expected = 0;
  for (const agentlog::Message& m : all.messages) expected += (m.level & team) != 0;
  EXPECT_EQ(only.messages.size(), expected);
  EXPECT_LT(only.messages.size(), all.messages.size());
  for (const agentlog::Message& m : only.messages) EXPECT_NE(m.level & team, 0u);
}

// A right-side agent writes its shapes turned by 180 degrees: the layer gets them turned back.
TEST_F(AgentMindFixture, ARightSidePlayersDrawingsAreTurnedToTheServersFrame) {
  const PlayerRef r9{Side::Right, 9}, l9{Side::Left, 9};
  const agentlog::DebugLog raw = agentlog::DebugLog::open(file(r9, ".log.gz"));
  const auto written = raw.decode_cycle(150).shapes;
  const auto drawn = mind().cycle(r9, 150, agentlog::kAllLevels).shapes;
  ASSERT_FALSE(written.empty());
  ASSERT_EQ(drawn.size(), written.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    EXPECT_DOUBLE_EQ(drawn[i].x, -written[i].x);
    EXPECT_DOUBLE_EQ(drawn[i].y, -written[i].y);
  }
  const agentlog::DebugLog left = agentlog::DebugLog::open(file(l9, ".log.gz"));
  const auto left_written = left.decode_cycle(150).shapes;
  const auto left_drawn = mind().cycle(l9, 150, agentlog::kAllLevels).shapes;
  ASSERT_EQ(left_drawn.size(), left_written.size());
  for (std::size_t i = 0; i < left_drawn.size(); ++i) EXPECT_DOUBLE_EQ(left_drawn[i].x, left_written[i].x);
  // And its belief agrees with the server: itself within the agents' localisation error.
  const monitor::Timeline& t = *game_->timeline;
  for (const int cycle : {60, 150, 250}) {
    const auto belief = mind().belief(r9, cycle);
    ASSERT_TRUE(belief && belief->self) << cycle;
    const model::WorldState world = t.world(*t.index_of(cycle, belief->time.stopped));
    EXPECT_LT((belief->self->pos - world.player(Side::Right, 9).position).norm(), 1.5) << "cycle " << cycle;
  }
}

TEST_F(AgentMindFixture, FindJumpsToTheNextAndPreviousMatchingCycle) {
  const PlayerRef r9{Side::Right, 9};
  const std::string needle = "intercept";  // in a third of the cycles of each log
  const std::vector<int> cycles = agentlog::search_log(*mind().player(r9)->log, needle);
  ASSERT_GE(cycles.size(), 3u) << "the fixture has fewer than 3 cycles with " << needle;
  using view::AgentSearchScope;
  const auto next = view::find_agent_match(mind(), needle, agentlog::kAllLevels, AgentSearchScope::ThisPlayer,
                                           {r9, cycles[1]}, true);
  ASSERT_TRUE(next);
  EXPECT_EQ(*next, (view::AgentMatch{r9, cycles[2]}));
  const auto previous = view::find_agent_match(mind(), needle, agentlog::kAllLevels, AgentSearchScope::ThisPlayer,
                                               {r9, cycles[1]}, false);
  ASSERT_TRUE(previous);
  EXPECT_EQ(*previous, (view::AgentMatch{r9, cycles[0]}));
  EXPECT_FALSE(view::find_agent_match(mind(), needle, agentlog::kAllLevels, AgentSearchScope::ThisPlayer,
                                      {r9, cycles.back()}, true));
  EXPECT_FALSE(view::find_agent_match(mind(), needle, 0, AgentSearchScope::ThisPlayer, {r9, 0}, true));
  // Every player: the earliest later cycle any log matches in (the player found comes with it).
  int earliest = 1 << 30;
  for (const view::AgentPlayer& p : mind().players())
    for (const int c : agentlog::search_log(*p.log, needle))
      if (c > cycles[1]) earliest = std::min(earliest, c);
  const auto any = view::find_agent_match(mind(), needle, agentlog::kAllLevels, AgentSearchScope::EveryPlayer,
                                          {{Side::Right, 11}, cycles[1]}, true);
  ASSERT_TRUE(any);
  EXPECT_EQ(any->cycle, earliest);
  EXPECT_NE(agentlog::search_log(*mind().player(any->player)->log, needle).size(), 0u);
  // The jump: the first show of that cycle.
  const view::TimelineSource source(game_->timeline);
  const auto show = view::show_of_cycle(source, any->cycle);
  ASSERT_TRUE(show);
  EXPECT_EQ(source.cycle(*show), any->cycle);
  EXPECT_TRUE(*show == 0 || source.cycle(*show - 1) < any->cycle);
  EXPECT_FALSE(view::show_of_cycle(source, 999999));
}

// The strip's numbers against the .dcl record and the game log read directly, at a few cycles.
TEST_F(AgentMindFixture, BeliefErrorsAgreeWithADirectComputation) {
  const PlayerRef r7{Side::Right, 7};
  const auto source = std::make_shared<view::TimelineSource>(game_->timeline);
  const view::BeliefErrorSeries series(*mind_, source, r7);
  ASSERT_TRUE(series.wait(20000));
  const auto& rows = series.rows();
  ASSERT_GT(rows.size(), 250u);
  const agentlog::DclFile dcl = agentlog::DclFile::open(file(r7, ".dcl.gz"));
  const monitor::Timeline& t = *game_->timeline;
  for (const int cycle : {30, 120, 222}) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.cycle == cycle; });
    ASSERT_NE(row, rows.end()) << cycle;
    agentlog::DebugView v = dcl.decode(dcl.cycle_records(cycle).back());
    agentlog::to_server_frame(v, Side::Right);
    const model::WorldState w = t.world(*t.index_of(cycle, 0));
    EXPECT_NEAR(row->error[view::kBeliefSelf], (v.self->pos - w.player(Side::Right, 7).position).norm(), 1e-4);
    EXPECT_NEAR(row->error[view::kBeliefBall], (v.ball->pos - w.ball.position).norm(), 1e-4);
    ASSERT_FALSE(v.opponents.empty());
    const agentlog::PlayerBelief& o = v.opponents.front();
    EXPECT_NEAR(row->error[static_cast<std::size_t>(view::belief_opponent(o.unum))],
                (o.pos - w.player(Side::Left, o.unum).position).norm(), 1e-4);
  }
  // The summary: nearest-rank median and p90 over every cycle's ball error, the worst first.
  std::vector<double> ball;
  for (const auto& r : rows)
    if (!std::isnan(r.error[view::kBeliefBall])) ball.push_back(r.error[view::kBeliefBall]);
  std::sort(ball.begin(), ball.end());
  const view::BeliefSummary s = view::summarize(rows, view::kBeliefBall);
  EXPECT_EQ(s.samples, ball.size());
  EXPECT_FLOAT_EQ(static_cast<float>(s.median), static_cast<float>(ball[(ball.size() + 1) / 2 - 1]));
  EXPECT_FLOAT_EQ(static_cast<float>(s.p90), static_cast<float>(ball[static_cast<std::size_t>(std::ceil(0.9 * ball.size())) - 1]));
  ASSERT_EQ(s.worst_rows.size(), view::kWorstShown);
  EXPECT_FLOAT_EQ(s.worst_rows[0].error[view::kBeliefBall], static_cast<float>(ball.back()));
  // The strip: its highest column is the worst cycle.
  const std::vector<float> cols = view::belief_strip_columns(rows, view::kBeliefBall, 100);
  EXPECT_FLOAT_EQ(*std::max_element(cols.begin(), cols.end(), [](float a, float b) {
    return std::isnan(a) || (!std::isnan(b) && a < b);
  }), static_cast<float>(ball.back()));
  EXPECT_EQ(view::row_at_column(rows, 0, 100).cycle, rows.front().cycle);
  EXPECT_EQ(view::row_at_column(rows, 99, 100).cycle, rows.back().cycle);
}

TEST_F(AgentMindFixture, TheLoaderOpensOffTheCallingThread) {
  view::AgentMindLoader loader;
  loader.start(kDir, teams_);
  std::optional<std::shared_ptr<const view::AgentMind>> got;
  for (int i = 0; i < 2000 && !got; ++i) {
    got = loader.take();
    if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(got);
  ASSERT_TRUE(*got);
  EXPECT_EQ((*got)->players().size(), 22u);
  EXPECT_FALSE(loader.loading());
  EXPECT_EQ(loader.status_line(), "");
}

}  // namespace
}  // namespace fieldlens
