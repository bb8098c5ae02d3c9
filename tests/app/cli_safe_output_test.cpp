// Every command on a log whose team names and messages hold invalid UTF-8, NUL, control
// characters and 10 kB strings (made here from a real fixture), and whose file name is no
// better: valid JSON (parsed back) or a clear error, and no raw control byte on a terminal.
// In-process, through the same run_* functions the CLI calls.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli/analyse_command.h"
#include "app/cli/bench_command.h"
#include "app/cli/decide_command.h"
#include "app/cli/eval_command.h"
#include "app/cli/info_command.h"
#include "app/cli/render_command.h"
#include "app/headless/image.h"
#include "app/render/field_layers.h"
#include "app/scene/scene_file.h"
#include "monitor/rcg_reader.h"
#include "tests/support/cli_run.h"
#include "tests/support/fixture_files.h"
#include "tests/support/hostile_log.h"
#include "tests/support/in_process_command.h"
#include "text/safe_text.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using fieldlens::test::terminal_fault;

using Output = fieldlens::test::CommandOutput;
const auto run = [](const auto& options, auto body) { return fieldlens::test::run_command(options, body); };

#define EXPECT_TERMINAL_CLEAN(s) EXPECT_EQ(terminal_fault(s), "") << (s).substr(0, 400)

class HostileLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string text = fieldlens::test::gunzip_file(FIELDLENS_FIXTURES_DIR "/game4_short_v6.rcg.gz");
    if (text.empty()) return;
    // One folder per process: ctest -j runs each test of this suite in its own process.
    dir_ = fs::path(FIELDLENS_TEST_OUTPUT_DIR) / "safe_output" / std::to_string(::getpid());
    fs::create_directories(dir_);
    // A file name is bytes too: it is echoed in messages and in JSON.
    log_ = (dir_ / "hostile\x1b[31m\xff.rcg").string();
    std::ofstream(log_, std::ios::binary) << fieldlens::test::hostile_strings_log(text);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void SetUp() override {
    if (log_.empty()) GTEST_SKIP() << "fixture absent: " FIELDLENS_FIXTURES_DIR "/game4_short_v6.rcg.gz";
  }
  static inline fs::path dir_;
  static inline std::string log_;
};

TEST_F(HostileLog, TheLogLoadsWithItsHostileNamesAndMessages) {
  const monitor::LoadResult r = monitor::load_rcg_file(log_);
  ASSERT_FALSE(r.error) << r.error->message;
  const auto teams = r.timeline->current_teams();
  EXPECT_EQ(teams[0].name, fieldlens::test::kHostileLeftName);
  EXPECT_EQ(teams[1].name, fieldlens::test::kHostileRightName);
  ASSERT_GT(r.timeline->message_count(), 1u);
  EXPECT_EQ(r.timeline->messages().front().text, fieldlens::test::kHostileMessage);
}

TEST_F(HostileLog, InfoJsonParsesBackWithTheNamesRepaired) {
  const Output o = run(fieldlens::cli::InfoOptions{log_, true}, fieldlens::cli::run_info);
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["teams"]["left"], text::valid_utf8(fieldlens::test::kHostileLeftName));
  EXPECT_EQ(j["teams"]["right"], text::valid_utf8(fieldlens::test::kHostileRightName));
  EXPECT_EQ(j["shows"], 199);
  EXPECT_TERMINAL_CLEAN(o.out);
  EXPECT_TERMINAL_CLEAN(o.err);
}

TEST_F(HostileLog, AnalyseJsonTextAndCsvStaySafe) {
  fieldlens::cli::AnalyseOptions o;
  o.inputs = {log_};
  o.json = true;
  o.csv_path = (dir_ / "analyse.csv").string();
  const Output j = run(o, fieldlens::cli::run_analyse);
  ASSERT_EQ(j.code, 0) << j.err;
  const json parsed = json::parse(j.out);
  EXPECT_EQ(parsed["games"][0]["teams"]["left"], text::valid_utf8(fieldlens::test::kHostileLeftName));
  EXPECT_EQ(parsed["games"][0]["file"], text::valid_utf8(log_));
  EXPECT_TERMINAL_CLEAN(j.out);
  EXPECT_TERMINAL_CLEAN(j.err);
  o.json = false;
  const Output t = run(o, fieldlens::cli::run_analyse);
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_TERMINAL_CLEAN(t.out);
  // The CSV keeps the file name's bytes (quoted), and reads back.
  fieldlens::cli::AnalyseOptions back;
  back.from_csv = {o.csv_path};
  back.json = true;
  const Output b = run(back, fieldlens::cli::run_analyse);
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(json::parse(b.out)["summary"], parsed["summary"]);
  EXPECT_TERMINAL_CLEAN(b.out);
}

TEST_F(HostileLog, InfoTextShowsTheControlsEscaped) {
  const Output o = run(fieldlens::cli::InfoOptions{log_, false}, fieldlens::cli::run_info);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TERMINAL_CLEAN(o.out);
  EXPECT_NE(o.out.find("\\x1b]0;pwned\\x07L"), std::string::npos) << o.out.substr(0, 300);
  EXPECT_NE(o.out.find("hostile\\x1b[31m\xEF\xBF\xBD.rcg"), std::string::npos) << o.out.substr(0, 300);
}

TEST_F(HostileLog, InfoOfAFaultQuotingLogBytesIsCleanToo) {
  // The fault's message quotes the bad token: here a team line whose score is control bytes.
  const fs::path bad = dir_ / "bad_team_line.rcg";
  std::ofstream(bad, std::ios::binary) << "ULG6\n(team 1 L R \x1b[2J\xff 0)\n";
  for (const bool as_json : {true, false}) {
    const Output o = run(fieldlens::cli::InfoOptions{bad.string(), as_json}, fieldlens::cli::run_info);
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(o.err.find("line 2 (byte 5): team: expected team scores, got '\\x1b[2J\xEF\xBF\xBD'"),
              std::string::npos) << o.err;
    EXPECT_TERMINAL_CLEAN(o.out);
    EXPECT_TERMINAL_CLEAN(o.err);
    if (as_json) {
      const json j = json::parse(o.out);
      EXPECT_EQ(j["error"]["line"], 2);
      EXPECT_EQ(j["error"]["byte_offset"], 5);
    }
  }
}

TEST_F(HostileLog, DecideJsonAndItsSavedSceneParseBack) {
  fieldlens::cli::DecideOptions d;
  d.log_path = log_;
  d.cycle = "150";
  d.json = true;
  d.save_scene = (dir_ / "hostile_scene.json").string();
  const Output o = run(d, fieldlens::cli::run_decide);
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["cycle"], 150);
  EXPECT_EQ(j["source"]["log"], text::valid_utf8(log_));
  EXPECT_TERMINAL_CLEAN(o.out);
  EXPECT_TERMINAL_CLEAN(o.err);
  // The scene file: JSON, loadable, with the names as valid UTF-8.
  const auto scene = fieldlens::scene::load_scene_file(d.save_scene);
  ASSERT_TRUE(scene) << scene.error();
  EXPECT_EQ(scene->world.team(model::Side::Left).name, text::valid_utf8(fieldlens::test::kHostileLeftName));
  EXPECT_EQ(scene->world.team(model::Side::Right).name, text::valid_utf8(fieldlens::test::kHostileRightName));
}

TEST_F(HostileLog, DecideTextAndItsErrorsAreClean) {
  fieldlens::cli::DecideOptions d;
  d.log_path = log_;
  d.cycle = "150";
  Output o = run(d, fieldlens::cli::run_decide);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TERMINAL_CLEAN(o.out);
  d.cycle = "99999";  // not in the log: the message names the log
  o = run(d, fieldlens::cli::run_decide);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("is not in " + text::terminal_safe(log_)), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
  d.cycle = "1\x1b[2J";  // a bad argument is echoed safely
  o = run(d, fieldlens::cli::run_decide);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("not '1\\x1b[2J'"), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
}

TEST_F(HostileLog, DecideOnAHostileSceneFileIsClean) {
  // A scene's JSON may hold control characters (escaped in JSON) and its parse errors quote
  // the raw bytes read.
  const fs::path scene = dir_ / "not_json.json";
  std::ofstream(scene, std::ios::binary) << "{\"fieldlens_scene\": 1, \x1b]0;t\x07\xff";
  fieldlens::cli::DecideOptions d;
  d.scene_path = scene.string();
  const Output o = run(d, fieldlens::cli::run_decide);
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("not JSON"), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
}

TEST_F(HostileLog, RenderWritesThePngAndCleanLines) {
  fieldlens::cli::RenderOptions r;
  r.log_path = log_;
  r.cycle = 150;
  r.size = "320x200";
  r.out = (dir_ / "hostile\x1b[2J.png").string();
  fs::remove(r.out);
  const Output o = run(r, fieldlens::cli::run_render);
  if (o.code == 1 && o.err.find("no headless OpenGL") != std::string::npos) GTEST_SKIP() << o.err;
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(fs::exists(r.out));
  EXPECT_EQ(o.out, text::terminal_safe(r.out) + "\n");
  EXPECT_TERMINAL_CLEAN(o.out);
  EXPECT_TERMINAL_CLEAN(o.err);
}

TEST_F(HostileLog, TheScoreboardLineIsSafeAndShort) {
  const monitor::LoadResult r = monitor::load_rcg_file(log_);
  ASSERT_FALSE(r.timeline->empty());
  const std::string line = fieldlens::render::scoreboard_text(r.timeline->world(150), "live \x1b[2J");
  EXPECT_TERMINAL_CLEAN(line);
  EXPECT_NE(line.find("\\x1b]0;pwned\\x07L"), std::string::npos) << line;
  EXPECT_LT(line.size(), 200u);  // the 10 kB name is cut
  EXPECT_NE(line.find("RRR..."), std::string::npos) << line;
}

// The binary itself, as issue #13's user ran it: `info --json` exited by SIGABRT here.
TEST_F(HostileLog, TheBinaryPrintsJsonWhereItAborted) {
  const fs::path plain = dir_ / "hostile_plain_name.rcg";
  fs::copy_file(log_, plain, fs::copy_options::overwrite_existing);
  const auto r = fieldlens::test::run_fieldlens("info --json " + plain.string());
  ASSERT_EQ(r.exit_code, 0) << r.output.substr(0, 300);
  EXPECT_EQ(json::parse(r.output)["teams"]["left"], text::valid_utf8(fieldlens::test::kHostileLeftName));
  const auto text_run = fieldlens::test::run_fieldlens("info " + plain.string(), fieldlens::test::Stderr::Merge);
  EXPECT_EQ(text_run.exit_code, 0);
  EXPECT_TERMINAL_CLEAN(text_run.output);
}

TEST(CommandArguments, EvalEchoesABadSideSafely) {
  fieldlens::cli::EvalOptions e;
  e.side = "\x1b]0;x\x07\xff";
  const Output o = run(e, fieldlens::cli::run_eval);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--side must be l or r, not '\\x1b]0;x\\x07\xEF\xBF\xBD'"), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
  e.side = "l";
  e.opponents = "1,2;\x1b[2J,3";
  const Output bad = run(e, fieldlens::cli::run_eval);
  EXPECT_EQ(bad.code, 2);
  EXPECT_TERMINAL_CLEAN(bad.err);
  e.opponents.reset();
  e.json = true;
  const Output ok = run(e, fieldlens::cli::run_eval);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(json::parse(ok.out)["side"], "l");
}

TEST(CommandArguments, BenchEchoesAnUnknownNameSafely) {
  fieldlens::cli::BenchOptions b;
  b.names = {"\x1b]0;x\x07\xc3"};
  const Output o = run(b, fieldlens::cli::run_bench);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("unknown benchmark '\\x1b]0;x\\x07\xEF\xBF\xBD'"), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
  b.names.clear();
  b.list = true;
  const Output list = run(b, fieldlens::cli::run_bench);
  EXPECT_EQ(list.code, 0);
  EXPECT_TERMINAL_CLEAN(list.out);
}

TEST(CommandArguments, BenchCaseThatThrowsIsAnErrorNotAnAbort) {
  ::setenv("FIELDLENS_BENCH_OVERLAYS", "heatmap,\x1b[2Jbogus", 1);
  fieldlens::cli::BenchOptions b;
  b.names = {"frame_overlays_static"};
  const Output o = run(b, fieldlens::cli::run_bench);
  ::unsetenv("FIELDLENS_BENCH_OVERLAYS");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("unknown overlay '\\x1b[2Jbogus'"), std::string::npos) << o.err;
  EXPECT_TERMINAL_CLEAN(o.err);
}

}  // namespace
