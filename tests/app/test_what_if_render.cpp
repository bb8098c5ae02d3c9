// `fieldlens render --scene FILE.json` as a user runs it: the scene's base world drawn with
// its what-if edits applied, exit codes and messages for bad combinations.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <sys/wait.h>

#include "app/headless/image.h"
#include "app/scene/scene_file.h"
#include "tests/support/cli_run.h"

namespace {

using fieldlens::test::CliRun;

CliRun run(const std::string& args) {
  return fieldlens::test::run_fieldlens(args, fieldlens::test::Stderr::Merge);
}

std::filesystem::path out_dir() {
  auto dir = std::filesystem::path(FIELDLENS_TEST_OUTPUT_DIR) / "what_if_render";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_scene(const fieldlens::scene::Scene& scene, const std::string& name) {
  const std::string path = (out_dir() / name).string();
  const std::string error = fieldlens::scene::save_scene_file(scene, path);
  EXPECT_TRUE(error.empty()) << error;
  return path;
}

fieldlens::headless::Image render_scene(const std::string& scene_path, const std::string& png) {
  const CliRun r = run("render --scene " + scene_path + " --no-ui --size 420x300 --out " + png);
  fieldlens::headless::Image image;
  if (r.output.find("no headless OpenGL") != std::string::npos) return image;  // the caller skips
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return image;
  std::string error;
  EXPECT_TRUE(fieldlens::headless::read_png(png, image, error)) << error;
  return image;
}

TEST(WhatIfRender, SceneEditsAreDrawnAndAnUneditedSceneDrawsItsWorld) {
  fieldlens::scene::Scene plain = fieldlens::scene::sandbox_scene();
  fieldlens::scene::Scene edited = plain;
  ASSERT_TRUE(edited.what_if.move_ball({30, 20}));
  ASSERT_TRUE(edited.what_if.move_player(model::PlayerRef{model::Side::Left, 9}, {40, -15}));
  // The same edited world as a base with no edits: what the edits must look like, minus ghosts.
  fieldlens::scene::Scene baked = plain;
  baked.world = edited.edited_world();

  const auto a = render_scene(write_scene(plain, "plain.json"), (out_dir() / "plain.png").string());
  const auto b = render_scene(write_scene(edited, "edited.json"), (out_dir() / "edited.png").string());
  const auto c = render_scene(write_scene(baked, "baked.json"), (out_dir() / "baked.png").string());
  if (a.width == 0) GTEST_SKIP() << "no headless EGL here";
  ASSERT_EQ(a.width, 420);
  ASSERT_EQ(b.width, 420);
  ASSERT_EQ(c.width, 420);
  const auto differing = [](const fieldlens::headless::Image& x, const fieldlens::headless::Image& y) {
    return fieldlens::headless::compare_images(x, y, 2).differing;
  };
  EXPECT_GT(differing(a, b), 100) << "the edits did not change the picture";
  // Edited vs baked: only the two faint ghosts (and their lines) differ.
  EXPECT_LT(differing(b, c), differing(a, b));
}

TEST(WhatIfRender, BadCombinationsAreBadUsageAndAMissingSceneFails) {
  const std::string scene = write_scene(fieldlens::scene::sandbox_scene(), "usage.json");
  const std::string png = (out_dir() / "usage.png").string();
  for (const std::string& args : {"render --scene " + scene,
                                  "render --scene " + scene + " --sample --out " + png,
                                  "render --scene " + scene + " --cycle 3 --out " + png}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("fieldlens render: "), std::string::npos) << r.output;
  }
  const CliRun missing = run("render --scene " + (out_dir() / "nope.json").string() + " --out " + png);
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("nope.json"), std::string::npos) << missing.output;
}

}  // namespace
