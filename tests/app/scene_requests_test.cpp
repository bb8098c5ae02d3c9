// File > New sandbox / Open scene / Save scene as the window runs them (no window needed):
// the sandbox's kick-off world, a scene saved from the GUI and loaded back holds the world,
// the edits, d_unit, formations and selection, and renders as `render --scene` renders it.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "app/gui/scene_requests.h"
#include "app/headless/headless_renderer.h"
#include "app/scene/embedded_formations.h"
#include "app/scene/scene_view.h"
#include "app/view/game_loading.h"
#include "test_support.h"

namespace fieldlens::gui {
namespace {

TEST(SceneRequests, TheSandboxIsBothTeamsAtKickOffInTheChosenFormations) {
  GameSession session;
  session.open_sample();
  view::ViewState view;
  view.what_if.add(view::new_player({model::Side::Left, 3}, {1, 1}));  // an edit of the old world
  view.current = 50;
  ASSERT_EQ(open_sandbox(session, view, "4-4-2", "4-3-3"), "");
  ASSERT_EQ(session.source().size(), 1u);
  const model::WorldState expected = model::kickoff_world(scene::embedded_formation("4-4-2").value(),
                                                          scene::embedded_formation("4-3-3").value(), {});
  EXPECT_EQ(session.source().world(0), expected);
  EXPECT_EQ(session.source().geometry(), model::FieldGeometry{});
  std::size_t on_pitch = 0;
  for (const model::Player& p : session.source().world(0).players) on_pitch += p.on_pitch();
  EXPECT_EQ(on_pitch, 22u);
  EXPECT_TRUE(view.what_if.empty());
  EXPECT_EQ(view.current, 0u);
  ASSERT_TRUE(view.formations);
  EXPECT_EQ((*view.formations)[0].name, "4-4-2");
  EXPECT_EQ((*view.formations)[1].name, "4-3-3");
  EXPECT_NE(open_sandbox(session, view, "4-4-2", "2-3-5"), "");  // unknown: an error, no change
  EXPECT_EQ((*view.formations)[1].name, "4-3-3");
}

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    session_.open_sample();
    ASSERT_GT(session_.source().size(), 100u);
    view_.current = 100;
    view_.params.d_unit = 3;
    view_.formations = std::array<model::Formation, 2>{scene::embedded_formation("4-3-3").value(),
                                                       scene::embedded_formation("4-4-2").value()};
    view_.selected = model::PlayerRef{model::Side::Left, 7};
    view_.overlays.set(view::Overlay::Decisions, true);
    // Edits: L7 moved and turned, the ball moved, R4 taken off.
    model::WhatIfLayer layer;
    layer.move_player({model::Side::Left, 7}, {30, -5});
    layer.set_body({model::Side::Left, 7}, 45);
    layer.move_ball({29, -4.5});
    layer.remove_player({model::Side::Right, 4});
    view_.what_if.load(layer);
  }
  void TearDown() override { std::filesystem::remove(path_); }

  GameSession session_;
  view::ViewState view_;
  const std::filesystem::path path_ = temp_path("scene.json");
};

TEST_F(SceneFiles, ASavedSceneLoadsBackWithItsWorldEditsParametersAndSelection) {
  ASSERT_EQ(save_scene(session_, view_, path_.string()), "");
  const model::WorldState recorded = session_.source().world(100);
  GameSession other;
  other.open_sample();
  view::ViewState loaded;
  ASSERT_EQ(open_scene(other, loaded, path_.string()), "");
  ASSERT_EQ(other.source().size(), 1u);
  EXPECT_EQ(other.source().world(0), recorded);
  EXPECT_EQ(loaded.what_if.layer(), view_.what_if.layer());
  EXPECT_DOUBLE_EQ(loaded.params.d_unit, 3);
  EXPECT_EQ(loaded.selected, view_.selected);
  ASSERT_TRUE(loaded.formations);
  EXPECT_EQ((*loaded.formations)[0].name, "4-3-3");
  EXPECT_EQ((*loaded.formations)[1].name, "4-4-2");
  const auto file = scene::load_scene_file(path_.string());
  ASSERT_TRUE(file);
  EXPECT_EQ(file.value().source.kind, "sample");
  EXPECT_EQ(file.value().source.cycle, recorded.cycle);
}

TEST_F(SceneFiles, TheLoadedSceneRendersAsRenderSceneAndAsBeforeSaving) {
  std::string error;
  auto renderer = headless::HeadlessRenderer::create(640, 400, error);
  if (!renderer) GTEST_SKIP() << "no headless EGL here: " << error;
  const view::FrameStatus status;
  view::ViewState before = view_;
  // What the GUI showed: the log's show 100 with the edits (the show as the only one, so
  // the timeline bar reads the same: a scene is one show).
  const view::TimelineSource shown(view::world_timeline(session_.source().world(100), session_.source().geometry(),
                                                        session_.source().player_types()));
  before.current = 0;
  const headless::Image saved_frame = renderer->render(before, shown, status);

  ASSERT_EQ(save_scene(session_, view_, path_.string()), "");
  GameSession other;
  view::ViewState loaded;
  loaded.overlays = view_.overlays;
  ASSERT_EQ(open_scene(other, loaded, path_.string()), "");
  const headless::Image loaded_frame = renderer->render(loaded, other.source(), status);

  // `render --scene`: the scene's world as a one-show source, show_scene into a fresh view.
  const scene::Scene sc = scene::load_scene_file(path_.string()).value();
  view::ViewState cli;
  cli.overlays = view_.overlays;
  scene::show_scene(sc, cli);
  const view::TimelineSource cli_source(view::world_timeline(sc.world, sc.field, sc.player_types));
  const headless::Image cli_frame = renderer->render(cli, cli_source, status);

  EXPECT_EQ(headless::compare_images(loaded_frame, cli_frame, 0).differing, 0u);
  EXPECT_EQ(headless::compare_images(loaded_frame, saved_frame, 0).differing, 0u);
  // And the edits are drawn: without them the frame differs.
  loaded.what_if.load({});
  EXPECT_GT(headless::compare_images(renderer->render(loaded, other.source(), status), cli_frame, 0).differing, 0u);
}

TEST_F(SceneFiles, BadPathsAreErrorsThatNameThemAndChangeNothing) {
  const std::size_t shows = session_.source().size();
  const std::string e = open_scene(session_, view_, "/nonexistent-dir/s.json");
  EXPECT_NE(e.find("/nonexistent-dir/s.json"), std::string::npos) << e;
  EXPECT_EQ(session_.source().size(), shows);
  EXPECT_FALSE(view_.what_if.empty());
  const std::string s = save_scene(session_, view_, "/nonexistent-dir/s.json");
  EXPECT_NE(s.find("/nonexistent-dir/s.json"), std::string::npos) << s;
}

TEST(SceneRequests, ForgettingTheWhatIfClearsEditsFormationsAndSelection) {
  view::ViewState view;
  view.what_if.remove({model::Side::Left, 2});
  view.formations = std::array<model::Formation, 2>{scene::embedded_formation("4-3-3").value(),
                                                    scene::embedded_formation("4-3-3").value()};
  view.selected = model::PlayerRef{model::Side::Right, 3};
  forget_what_if(view);
  EXPECT_TRUE(view.what_if.empty());
  EXPECT_FALSE(view.what_if.history().can_undo());
  EXPECT_FALSE(view.formations);
  EXPECT_FALSE(view.selected);
}

}  // namespace
}  // namespace fieldlens::gui
