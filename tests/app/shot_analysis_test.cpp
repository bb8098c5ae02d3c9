// The Analysis panel's holder (app/view/shot_analysis.h) against `fieldlens analyse` run
// in-process on the same real logs: the same shots, number for number, and the same summary.
#include "app/view/shot_analysis.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/cli/analyse_command.h"
#include "app/view/shot_jump.h"
#include "app/view/shot_marks.h"
#include "app/view/timeline_source.h"
#include "monitor/rcg_reader.h"
#include "tests/support/in_process_command.h"

namespace fieldlens {
namespace {

const std::string kCorpus = std::string(FIELDLENS_FIXTURES_DIR) + "/corpus";
const std::string kOut = std::string(FIELDLENS_TEST_OUTPUT_DIR);

nlohmann::json analyse(const std::vector<std::string>& inputs, int expected_code = 0) {
  cli::AnalyseOptions o;
  o.inputs = inputs;
  o.json = true;
  o.jobs = 2;
  const test::CommandOutput r = test::run_command(o, cli::run_analyse);
  EXPECT_EQ(r.code, expected_code) << r.err;
  return nlohmann::json::parse(r.out);
}

void expect_same_shots(const view::AnalysisResult& held, const nlohmann::json& j) {
  ASSERT_EQ(held.rows.size(), j["shots"].size());
  for (std::size_t i = 0; i < held.rows.size(); ++i) {
    const analysis::ShotRow& r = held.rows[i];
    const nlohmann::json& s = j["shots"][i];
    SCOPED_TRACE("shot " + std::to_string(i) + " at cycle " + std::to_string(r.cycle));
    EXPECT_EQ(r.file, s["file"].get<std::string>());
    EXPECT_EQ(r.cycle, s["cycle"].get<int>());
    EXPECT_EQ(std::string(1, r.side), s["side"].get<std::string>());
    EXPECT_EQ(r.unum, s["unum"].get<int>());
    EXPECT_EQ(r.d, s["d"].get<double>());
    EXPECT_EQ(r.s, s["s"].get<double>());
    ASSERT_TRUE(r.xg);
    EXPECT_EQ(*r.xg, s["xg"].get<double>());
    EXPECT_EQ(r.outcome, s["outcome"].get<std::string>());
  }
  EXPECT_EQ(cli::summary_json(held.summary), j["summary"]);
}

TEST(ShotAnalysis, TheOpenLogsShotsAndSummaryAreAnalysesOwn) {
  const std::string log = kCorpus + "/corpus01_v6.rcg.gz";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "corpus fixture missing: " << log;
  const monitor::LoadResult loaded = monitor::load_rcg_file(log);
  ASSERT_FALSE(loaded.timeline->empty());
  view::ShotAnalysis holder;
  // Not while the log loads: nothing runs, nothing is shown.
  EXPECT_FALSE(holder.update(loaded.timeline, log, 1.0, /*loading=*/true));
  EXPECT_FALSE(holder.running());
  EXPECT_EQ(holder.open_log(), nullptr);
  holder.update(loaded.timeline, log, 1.0, false);
  ASSERT_TRUE(holder.wait(20000));
  EXPECT_TRUE(holder.update(loaded.timeline, log, 1.0, false));  // the result is news once
  EXPECT_FALSE(holder.update(loaded.timeline, log, 1.0, false));
  const auto held = holder.open_log();
  ASSERT_NE(held, nullptr);
  EXPECT_FALSE(held->folder);
  ASSERT_EQ(held->games.size(), 1u);
  EXPECT_EQ(held->games[0].goals, 7);
  EXPECT_TRUE(held->failures.empty());
  expect_same_shots(*held, analyse({log}));
  // Each row knows its kick's show in the timeline the window shows.
  for (const analysis::ShotRow& r : held->rows) EXPECT_EQ(loaded.timeline->key(r.show).cycle, r.cycle);

  // Another d_unit (the panel's Apply): analysed again, S at the new d_unit.
  holder.update(loaded.timeline, log, 20.0, false);
  ASSERT_TRUE(holder.wait(20000));
  const auto again = holder.open_log();
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->d_unit, 20.0);
  ASSERT_EQ(again->rows.size(), held->rows.size());
  EXPECT_GT(again->rows[0].s, held->rows[0].s);  // a longer unit: the same metres are fewer units
}

// A folder with two real games and a file that is no log: progress counts all three, the
// failure is listed, the two games are analysed as `fieldlens analyse FOLDER` analyses them.
TEST(ShotAnalysis, AFolderIsAnalysedAsAnalyseDoesWithItsFailuresListed) {
  const std::string a = kCorpus + "/corpus01_v6.rcg.gz", b = kCorpus + "/corpus02_v6.rcg.gz";
  if (!std::filesystem::exists(a) || !std::filesystem::exists(b)) GTEST_SKIP() << "corpus fixtures missing";
  const std::filesystem::path folder = kOut + "/shot_analysis_folder";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  std::filesystem::create_symlink(a, folder / "a.rcg.gz");
  std::filesystem::create_symlink(b, folder / "b.rcg.gz");
  std::ofstream(folder / "c_not_a_log.rcg") << "this is not a game log\n";

  view::ShotAnalysis holder;
  holder.analyse_folder(folder.string(), 1.0, 2);
  ASSERT_TRUE(holder.wait(30000));
  const view::AnalysisProgress p = holder.folder_progress();
  EXPECT_FALSE(p.running);
  EXPECT_EQ(p.files_total, 3u);
  EXPECT_EQ(p.files_done, 3u);
  const auto held = holder.folder();
  ASSERT_NE(held, nullptr);
  EXPECT_TRUE(held->folder);
  EXPECT_EQ(p.shots, held->rows.size());
  ASSERT_EQ(held->games.size(), 2u);
  ASSERT_EQ(held->failures.size(), 1u);
  EXPECT_NE(held->failures[0].find("c_not_a_log.rcg"), std::string::npos) << held->failures[0];
  expect_same_shots(*held, analyse({folder.string()}, /*expected_code=*/1));
  EXPECT_EQ(holder.open_log(), nullptr);  // the open log's analysis is apart
}

// The decision strip marks each shot of the open log at its kick's show, goals apart; the
// panel's click on a shot puts the timeline there with the shooter selected and the heatmap on.
TEST(ShotAnalysis, TheStripMarksTheShotsAtTheirCyclesAndAJumpGoesThere) {
  const std::string log = kCorpus + "/corpus01_v6.rcg.gz";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << "corpus fixture missing: " << log;
  const monitor::LoadResult loaded = monitor::load_rcg_file(log);
  view::ShotAnalysis holder;
  holder.update(loaded.timeline, log, 1.0, false);
  ASSERT_TRUE(holder.wait(20000));
  const auto held = holder.open_log();
  ASSERT_NE(held, nullptr);
  const view::TimelineSource source(loaded.timeline);
  const std::vector<view::ShotMark> marks = view::shot_marks(*held, source);
  ASSERT_EQ(marks.size(), held->rows.size());
  int goals = 0;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    EXPECT_EQ(source.cycle(marks[i].show), held->rows[i].cycle);
    EXPECT_EQ(marks[i].show, held->rows[i].show);
    EXPECT_EQ(marks[i].goal, held->rows[i].outcome == "goal");
    EXPECT_EQ(marks[i].row, i);
    goals += marks[i].goal;
  }
  const analysis::ShotRow& first = held->rows[0];  // 574 r9, d 1.2, saved (the panel's golden)
  EXPECT_EQ(view::shot_mark_text(first).rfind("shot " + std::string(1, first.side) + std::to_string(first.unum), 0), 0u)
      << view::shot_mark_text(first);
  EXPECT_NE(view::shot_mark_text(first).find(first.outcome), std::string::npos);
  EXPECT_EQ(goals, 7);
  // A source that does not hold the kicks (another, shorter game): no marks.
  const view::WorldListSource other({loaded.timeline->world(0)}, {}, {});
  EXPECT_TRUE(view::shot_marks(*held, other).empty());

  const analysis::ShotRow& r = held->rows.back();
  const view::ShotJump jump{log, r.show, r.cycle, {r.side == 'l' ? model::Side::Left : model::Side::Right, r.unum}};
  view::ViewState view;
  view.playing = true;
  view.auto_select = true;
  ASSERT_TRUE(view::jump_to_shot(view, source, jump));
  EXPECT_EQ(view.current, r.show);
  EXPECT_FALSE(view.playing);
  EXPECT_FALSE(view.auto_select);
  EXPECT_EQ(view.selected, jump.shooter);
  EXPECT_TRUE(view.overlays[view::Overlay::Heatmap]);
  // A show index that is not the cycle's (a row read back from CSV holds 0): found by cycle.
  view::ShotJump by_cycle = jump;
  by_cycle.show = 0;
  const auto found = view::shot_show(source, by_cycle);
  ASSERT_TRUE(found);
  EXPECT_EQ(source.cycle(*found), r.cycle);
  EXPECT_LE(*found, r.show);  // the cycle's first show
  by_cycle.cycle = 999999;
  view::ViewState untouched;
  EXPECT_FALSE(view::jump_to_shot(untouched, source, by_cycle));
  EXPECT_EQ(untouched.current, 0u);
}

}  // namespace
}  // namespace fieldlens
