// `fieldlens render` as a user runs it: exit codes, messages, files written.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <sys/wait.h>

#include "app/headless/image.h"
#include "tests/support/cli_run.h"

namespace {

using fieldlens::test::CliRun;
using fieldlens::test::Stderr;

CliRun run_env(const std::string& env_prefix, const std::string& args) {
  return fieldlens::test::run_fieldlens(args, Stderr::Merge, env_prefix);
}

CliRun run(const std::string& args) { return run_env("", args); }

std::filesystem::path out_dir() {
  auto dir = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / "render_command";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RenderCommand, UnknownOverlayIsBadUsageListingTheValidOnes) {
  const CliRun r = run("render --sample --cycle 1100 --overlays heatmap,bogus --out " + (out_dir() / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown overlay 'bogus'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("heatmap,arcs,gradient,decisions,zones,trust"), std::string::npos) << r.output;
}

TEST(RenderCommand, BadArgumentsExitTwoWithAMessage) {
  const std::string png = (out_dir() / "y.png").string();
  for (const std::string& args : std::vector<std::string>{"render --sample --cycle 1100 --size 12xfoo --out " + png,
                                  "render --sample --cycle 1100 --select z3 --out " + png,
                                  "render --sample --cycle 1100",
                                  "render --cycle 1100 --out " + png,
                                  "render --sample --cycle 99999 --out " + png,
                                  "render --sample --cycles 9:3 --out-dir " + out_dir().string()}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("fieldlens render: "), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(RenderCommand, EveryOverlayRendersAtTheAskedSize) {
  const auto png = out_dir() / "all_overlays.png";
  std::filesystem::remove(png);
  const CliRun r = run("render --sample --cycle 1100 --size 320x200 --select l6 --no-ui "
                       "--overlays heatmap,arcs,gradient,decisions,zones,trust --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  fieldlens::headless::Image image;
  std::string error;
  ASSERT_TRUE(fieldlens::headless::read_png(png.string(), image, error)) << error;
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
}

// `--overlays trails` draws the window's trails: the same picture as the trails golden, which
// the same frame without them does not match.
TEST(RenderCommand, TrailsHeadlessAreTheWindowsTrails) {
  const std::string golden_path = std::string(FIELDLENS_GOLDEN_DIR) + "/tools_1137_trails.png";
  fieldlens::headless::Image golden;
  std::string error;
  ASSERT_TRUE(fieldlens::headless::read_png(golden_path, golden, error)) << error;
  const auto differing = [&](const std::string& overlays) {
    const auto png = out_dir() / "trails.png";
    std::filesystem::remove(png);
    const CliRun r = run("render --sample --cycle 1137 --size 640x400 --select r9 --no-ui " + overlays + " --out " +
                         png.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    fieldlens::headless::Image image;
    EXPECT_TRUE(fieldlens::headless::read_png(png.string(), image, error)) << error;
    return fieldlens::headless::compare_images(golden, image, 8).differing;
  };
  const long allowed = static_cast<long>(0.003 * 640 * 400);  // the screenshot goldens' share
  EXPECT_LE(differing("--overlays trails"), allowed) << "differs from " << golden_path;
  EXPECT_GT(differing(""), allowed) << "without trails the frame matches the trails golden";
}

// --overlays xg: the heatmap with the fitted xG field, the bundled model unless --xg-model
// names another; a model file that is not one is bad usage naming the option and the file.
TEST(RenderCommand, TheXgFieldRendersAndABadModelFileIsNamed) {
  const auto png = out_dir() / "xg.png";
  std::filesystem::remove(png);
  const CliRun r = run("render --sample --cycle 1135 --size 320x200 --select r9 --no-ui --overlays xg --out " +
                       png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(png));
  const auto bad = out_dir() / "not_a_model.json";
  { std::FILE* f = std::fopen(bad.c_str(), "w"); ASSERT_TRUE(f); std::fputs("{\"format\": \"other\"}", f); std::fclose(f); }
  const CliRun b = run("render --sample --cycle 1135 --overlays xg --xg-model " + bad.string() + " --out " +
                       png.string());
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("--xg-model " + bad.string() + ": /format"), std::string::npos) << b.output;
  const CliRun missing = run("render --sample --cycle 1135 --overlays xg --xg-model /nonexistent/m.json --out " +
                             png.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/m.json: cannot read it"), std::string::npos) << missing.output;
}

TEST(RenderCommand, SeriesWritesOneFramePerStep) {
  const auto dir = out_dir() / "series";
  std::filesystem::remove_all(dir);
  const CliRun r = run("render --sample --cycles 1100:1120:10 --size 200x130 --out-dir " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"frame_01100.png", "frame_01110.png", "frame_01120.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  EXPECT_NE(r.output.find("3/3"), std::string::npos) << r.output;  // the progress bar
}

TEST(RenderCommand, AMissingLogIsAFailureNamingIt) {
  const CliRun r = run("render /nonexistent/game.rcg --cycle 1 --out " + (out_dir() / "z.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("/nonexistent/game.rcg"), std::string::npos) << r.output;
}

}  // namespace

namespace {

TEST(NoDisplay, TheDefaultSaysSoInOneLineAndWritesTheSamplesFirstFrame) {
  const auto dir = out_dir() / "runtime";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliRun r = run_env("env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME=" + (dir / "config").string() +
                               " XDG_RUNTIME_DIR=" + dir.string(), "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir / "fieldlens-frame.png").string()), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "fieldlens-frame.png"));
}

// The no-display frame opens as the window does: with the analysis (heatmap, arcs,
// decisions) on by default, and off once the user's settings say so.
TEST(NoDisplay, TheFirstFrameShowsTheAnalysisUnlessTheSettingsTurnItOff) {
  const auto dir = out_dir() / "analysis";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "config" / "fieldlens");
  const auto frame_with = [&](const std::string& config) {
    const CliRun r = run_env("env -u DISPLAY -u WAYLAND_DISPLAY XDG_RUNTIME_DIR=" + dir.string() +
                                 " XDG_CONFIG_HOME=" + config, "");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    fieldlens::headless::Image image;
    std::string error;
    EXPECT_TRUE(fieldlens::headless::read_png((dir / "fieldlens-frame.png").string(), image, error)) << error;
    return image;
  };
  const auto first_run = frame_with((dir / "no-config").string());
  {
    std::FILE* f = std::fopen((dir / "config" / "fieldlens" / "settings.json").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(R"({"overlays": {"heatmap": false, "arcs": false, "decisions": false}})", f);
    std::fclose(f);
  }
  const auto turned_off = frame_with((dir / "config").string());
  ASSERT_EQ(first_run.width, turned_off.width);
  ASSERT_EQ(first_run.height, turned_off.height);
  const auto diff = fieldlens::headless::compare_images(turned_off, first_run, 30);
  // The heatmap alone colours most of the pitch.
  EXPECT_GT(diff.differing, static_cast<long>(first_run.width) * first_run.height / 5)
      << "the default frame barely differs from the one without analysis";
}

TEST(NoDisplay, ALogWithoutShowsFails) {
  const auto bad = out_dir() / "not_a_log.rcg";
  { std::FILE* f = std::fopen(bad.c_str(), "w"); std::fputs("garbage\n", f); std::fclose(f); }
  const CliRun r = run_env("env -u DISPLAY -u WAYLAND_DISPLAY", bad.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("not_a_log.rcg"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// --agent-logs: the agent and belief layers headless from a folder of librcsc files, and a
// clear failure for a folder without any (game5_debug; skips without it).
TEST(RenderCommand, AgentLogsDrawTheAgentLayersOrSayWhyNot) {
  const std::string dir = std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug";
  if (!std::filesystem::exists(dir + "/game5_v6.rcg.gz")) GTEST_SKIP() << "fixture absent: " << dir;
  const auto png = out_dir() / "agent_layers.png";
  std::filesystem::remove(png);
  const std::string base = "render " + dir + "/game5_v6.rcg.gz --cycle 150 --size 320x200 --select r9 --no-ui ";
  const CliRun r = run(base + "--overlays agent,belief --agent-logs " + dir + " --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(png));
  const CliRun none = run(base + "--overlays agent --agent-logs " + out_dir().string() + " --out " + png.string());
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("no agent files"), std::string::npos) << none.output;
}

}  // namespace
