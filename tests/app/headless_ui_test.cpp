// Drives the real frame headless (EGL) with injected ImGui 1.86 input: click a player,
// press keys, drag the scrubber; checks the resulting view state.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "imgui.h"

#include "app/headless/headless_renderer.h"
#include "app/render/field_layers.h"
#include "app/ui/panels.h"
#include "app/view/decision_series.h"
#include "app/view/keys.h"
#include "app/view/picking.h"
#include "app/view/playback.h"
#include "app/view/referee_commands.h"
#include "scene.h"

namespace fieldlens {
namespace {

class HeadlessUi : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<model::WorldState> worlds;
    for (int i = 0; i < 60; ++i) {
      model::WorldState w = testing::attack_scene(100 + i);
      w.ball.position.x() += 0.2 * i;
      worlds.push_back(w);
    }
    source_ = std::make_unique<view::WorldListSource>(worlds, model::FieldGeometry{}, testing::three_types());
    source_->set_marks({{view::TimelineMark::Kind::Goal, 30, 130, "goal 0-1"}});
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(1280, 800, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    idle(2);
  }
  void idle(int frames = 1) {
    for (int i = 0; i < frames; ++i) renderer_->frame(view_, *source_, status_);
  }
  void move_mouse(double x, double y) {
    renderer_->io().MousePos = ImVec2(static_cast<float>(x), static_cast<float>(y));
    idle();
  }
  void click(double x, double y) {
    move_mouse(x, y);
    renderer_->io().MouseDown[0] = true;
    idle();
    renderer_->io().MouseDown[0] = false;
    idle();
  }
  void press(int key, bool ctrl = false) {
    ImGuiIO& io = renderer_->io();
    io.KeyCtrl = ctrl;
    io.KeysDown[key] = true;
    idle();
    io.KeysDown[key] = false;
    idle();
    io.KeyCtrl = false;
  }
  view::FieldTransform transform() const {
    return view::FieldTransform(renderer_->renderer().field_viewport(), source_->geometry(), view_.camera);
  }

  std::unique_ptr<view::WorldListSource> source_;
  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  view::ViewState view_;
  view::FrameStatus status_;
};

TEST_F(HeadlessUi, ClickingAPlayerSelectsItAndClickingGrassUnselects) {
  const model::Vec2 l9 = transform().to_screen(source_->world(0).player(model::Side::Left, 9).position);
  click(l9.x() + 2, l9.y() + 1);
  ASSERT_TRUE(view_.selected);
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Left, 9}));
  // r5 is clear of the inspector panel (which takes the clicks over it).
  const model::Vec2 r5 = transform().to_screen(source_->world(0).player(model::Side::Right, 5).position);
  click(r5.x(), r5.y());
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Right, 5}));
  const model::Vec2 grass = transform().to_screen({0, 30});
  click(grass.x(), grass.y());
  EXPECT_FALSE(view_.selected);
}

// The side panel docks right of the pitch: the field's viewport ends where the panel starts,
// dragging the panel's left edge widens it (the field narrows with it), F9 hides it and the
// field takes the whole width.
TEST_F(HeadlessUi, TheSidePanelDocksBesideTheFieldResizesByItsEdgeAndF9HidesIt) {
  const auto& panel = renderer_->renderer().side_panel_rect();
  const auto field_right = [&] {
    const view::Viewport& v = renderer_->renderer().field_viewport();
    return v.origin.x() + v.size.x();
  };
  ASSERT_GT(panel[2], ui::kSidePanelMinWidth - 1);
  EXPECT_NEAR(panel[0] + panel[2], 1280, 0.5);
  EXPECT_NEAR(field_right(), panel[0], 0.5);
  EXPECT_GT(panel[3], 300);  // from the menu down to the timeline

  const double before = view_.side_panel_width;
  const float edge = panel[0], middle = panel[1] + panel[3] / 2;
  move_mouse(edge, middle);
  renderer_->io().MouseDown[0] = true;
  idle();
  for (int i = 1; i <= 4; ++i) move_mouse(edge - 25.0 * i, middle);
  renderer_->io().MouseDown[0] = false;
  idle();
  EXPECT_NEAR(view_.side_panel_width, before + 100, 1);
  EXPECT_NEAR(field_right(), 1280 - (before + 100), 1);
  EXPECT_FALSE(view_.selected);  // the drag was the splitter's, not the field's

  press(view::keys::function_key(9));
  EXPECT_FALSE(view_.show_side_panel);
  EXPECT_EQ(panel[2], 0);
  EXPECT_NEAR(field_right(), 1280, 0.5);
  press(view::keys::function_key(9));
  EXPECT_TRUE(view_.show_side_panel);
  EXPECT_NEAR(field_right(), 1280 - (before + 100), 1);
}

// Picking follows the docked viewport: with a wide panel, the player drawn at the narrowed
// field's place is the one a click there selects.
TEST_F(HeadlessUi, AClickSelectsThePlayerWhereTheNarrowedFieldDrawsIt) {
  view_.side_panel_width = 500;
  idle(2);
  ASSERT_NEAR(renderer_->renderer().field_viewport().size.x(), 780, 0.5);
  const model::Vec2 r5 = transform().to_screen(source_->world(0).player(model::Side::Right, 5).position);
  ASSERT_LT(r5.x(), 780);
  click(r5.x(), r5.y());
  ASSERT_TRUE(view_.selected);
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Right, 5}));
}

TEST_F(HeadlessUi, ViewKeysToggleConesOffsideOverlaysZoomAndTeamAutoSelect) {
  press(view::keys::letter('V'));
  EXPECT_TRUE(view_.show_view_cones);
  press(view::keys::letter('O'));
  EXPECT_TRUE(view_.show_offside_lines);
  EXPECT_FALSE(view_.show_open_dialog);
  press(view::keys::letter('O'), /*ctrl=*/true);
  EXPECT_TRUE(view_.show_open_dialog);
  view_.show_open_dialog = false;
  idle(2);
  press(view::keys::function_key(2));
  EXPECT_TRUE(view_.overlays[view::Overlay::Heatmap]);
  press(view::keys::function_key(7));
  EXPECT_TRUE(view_.overlays[view::Overlay::Trust]);
  press(view::keys::function_key(2));
  EXPECT_FALSE(view_.overlays[view::Overlay::Heatmap]);
  const double zoom = view_.camera.zoom;
  press(view::keys::letter('Z'));
  EXPECT_NEAR(view_.camera.zoom, zoom * 1.25, 1e-9);
  press(view::keys::letter('X'));
  press(view::keys::letter('X'));
  EXPECT_NEAR(view_.camera.zoom, zoom / 1.25, 1e-9);
  const model::WorldState& w = source_->world(0);
  press(view::keys::letter('R'));
  ASSERT_TRUE(view_.selected);
  EXPECT_EQ(view_.selected->side, model::Side::Right);
  EXPECT_EQ(*view_.selected, *view::nearest_to_ball(w, model::Side::Right));
  press(view::keys::letter('L'));
  EXPECT_EQ(*view_.selected, *view::nearest_to_ball(w, model::Side::Left));
  press(view::keys::letter('L'));  // again: stops following
  EXPECT_FALSE(view_.auto_select);
}

TEST_F(HeadlessUi, SpaceTogglesPlayAndTheFrameAdvancesWhilePlaying) {
  move_mouse(600, 400);
  press(view::keys::kSpace);
  EXPECT_TRUE(view_.playing);
  view::advance_playback(view_, 0.5, source_->size());
  EXPECT_EQ(view_.current, 5u);
  press(view::keys::kSpace);
  EXPECT_FALSE(view_.playing);
}

TEST_F(HeadlessUi, KeysStepJumpAndSelect) {
  press(view::keys::kRight);
  press(view::keys::kRight);
  EXPECT_EQ(view_.current, 2u);
  press(view::keys::kLeft);
  EXPECT_EQ(view_.current, 1u);
  press(view::keys::kEnd);
  EXPECT_EQ(view_.current, 59u);
  press(view::keys::kHome);
  EXPECT_EQ(view_.current, 0u);
  press(view::keys::letter('G'));
  EXPECT_EQ(view_.current, 30u);
  press(view::keys::kEnd);
  press(view::keys::letter('G'), /*ctrl=*/true);
  EXPECT_EQ(view_.current, 30u);
  press(view::keys::kDigit0 + 7);
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Left, 7}));
  press(view::keys::kMinus, /*ctrl=*/true);
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Right, 11}));
  press(view::keys::letter('U'));
  EXPECT_FALSE(view_.selected);
  press(view::keys::kUp, /*ctrl=*/true);
  EXPECT_DOUBLE_EQ(view_.speed(), 2.0);
  press(view::keys::kF1);
  EXPECT_TRUE(view_.show_help);
  press(view::keys::letter('H'), /*ctrl=*/true);
  EXPECT_TRUE(view_.show_player_types);
  press(view::keys::letter('S'));
  EXPECT_TRUE(view_.show_stamina);
  EXPECT_FALSE(view_.camera.swapped);
  press(view::keys::letter('R'), /*ctrl=*/true);
  EXPECT_TRUE(view_.camera.swapped);
  press(view::keys::letter('A'));
  EXPECT_TRUE(view_.auto_select);
  EXPECT_EQ(*view_.selected, (model::PlayerRef{model::Side::Left, 9}));  // nearest the ball
  if (std::getenv("FIELDLENS_UI_TEST_PNG")) {
    std::string error;
    headless::write_png(std::getenv("FIELDLENS_UI_TEST_PNG"), renderer_->read_pixels(), error);
  }
}

// File > Save scene in the window: Enter saves the name field's file in the folder shown;
// when that file exists, Enter asks first and saves nothing.
TEST_F(HeadlessUi, SaveSceneSavesTheNamedFileAndAsksBeforeWritingOverIt) {
  const std::filesystem::path before = std::filesystem::current_path();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fieldlens_save_ui_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);  // the dialog opens in the working folder
  const auto enter = [&] {
    renderer_->io().KeysDown[view::keys::kEnter] = true;
    view::UiRequests r = renderer_->frame(view_, *source_, status_);
    renderer_->io().KeysDown[view::keys::kEnter] = false;
    idle();
    return r.save_scene;
  };
  view_.show_save_scene_dialog = true;
  idle(3);
  EXPECT_EQ(enter(), (dir / "fieldlens-scene.json").string());
  EXPECT_FALSE(view_.show_save_scene_dialog);

  std::ofstream(dir / "fieldlens-scene.json") << "{}";
  view_.show_save_scene_dialog = true;
  idle(3);
  EXPECT_EQ(enter(), std::nullopt);
  EXPECT_TRUE(view_.show_save_scene_dialog);  // asking "write over it?"
  if (std::getenv("FIELDLENS_UI_TEST_PNG")) {
    std::string error;
    headless::write_png(std::string(std::getenv("FIELDLENS_UI_TEST_PNG")) + ".save.png", renderer_->read_pixels(),
                        error);
  }
  std::filesystem::current_path(before);
  std::filesystem::remove_all(dir);
}

TEST_F(HeadlessUi, DraggingTheScrubberSeeks) {
  const auto [x, y, w, h] = renderer_->renderer().scrubber_rect();
  ASSERT_GT(w, 100.0f);
  const float cy = y + h / 2;
  move_mouse(x + 0.1 * w, cy);
  renderer_->io().MouseDown[0] = true;
  idle();
  EXPECT_EQ(view_.current, view::scrub_index(x + 0.1 * w, x, w, source_->size()));
  renderer_->io().MousePos = ImVec2(x + 0.75f * w, cy);
  idle();
  renderer_->io().MouseDown[0] = false;
  idle();
  EXPECT_EQ(view_.current, view::scrub_index(x + 0.75 * w, x, w, source_->size()));
  EXPECT_GT(view_.current, 40u);
  EXPECT_FALSE(view_.playing);
}

// Shift+click on the scrubber sets the loop (from the current show, then its nearer end)
// without seeking.
TEST_F(HeadlessUi, ShiftClickOnTheScrubberSetsTheLoop) {
  const auto [x, y, w, h] = renderer_->renderer().scrubber_rect();
  ASSERT_GT(w, 100.0f);
  view_.current = 10;
  renderer_->io().KeyShift = true;
  click(x + 0.5 * w, y + h / 2);
  const std::size_t mid = view::scrub_index(x + 0.5 * w, x, w, source_->size());
  EXPECT_EQ(view_.loop, (view::LoopRange{10, mid}));
  click(x + 0.3 * w, y + h / 2);  // nearer the first end than the last
  const std::size_t third = view::scrub_index(x + 0.3 * w, x, w, source_->size());
  renderer_->io().KeyShift = false;
  EXPECT_EQ(view_.loop, (view::LoopRange{third, mid}));
  EXPECT_EQ(view_.current, 10u);  // no seek
}

TEST_F(HeadlessUi, TheDecisionStripSitsUnderTheScrubberAndAClickSeeks) {
  EXPECT_EQ(renderer_->renderer().decision_strip_rect()[2], 0.0f);  // no series from the host: no strip
  const double field_height = renderer_->renderer().field_viewport().size.y();
  ASSERT_TRUE(render::default_formation());
  const model::Formation& f = *render::default_formation();
  view::DecisionSeries series(std::make_shared<view::WorldListSource>(*source_), view::SeriesConfig{{f, f}, {}});
  ASSERT_TRUE(series.wait_for(source_->size(), 20000));
  status_.decisions = &series;
  idle(2);
  const auto [x, y, w, h] = renderer_->renderer().decision_strip_rect();
  ASSERT_GT(w, 100.0f);
  ASSERT_GT(h, 20.0f);
  const auto scrubber = renderer_->renderer().scrubber_rect();
  EXPECT_GE(y, scrubber[1] + scrubber[3]);  // under the scrubber
  EXPECT_NEAR(renderer_->renderer().field_viewport().size.y(), field_height - ui::kDecisionStripHeight, 0.5);
  click(x + 0.4 * w, y + h / 2);
  EXPECT_EQ(view_.current, view::scrub_index(x + 0.4 * w, x, w, source_->size()));
  EXPECT_GT(view_.current, 10u);
  view_.show_decision_strip = false;  // View > Decision strip off
  idle();
  EXPECT_EQ(renderer_->renderer().decision_strip_rect()[2], 0.0f);
  EXPECT_NEAR(renderer_->renderer().field_viewport().size.y(), field_height, 0.5);
  status_.decisions = nullptr;
}

TEST_F(HeadlessUi, WheelZoomsAboutTheCursorAndIFits) {
  const model::Vec2 cursor{900, 300};
  const model::Vec2 before = transform().to_field(cursor);
  renderer_->io().MousePos = ImVec2(900, 300);
  renderer_->io().MouseWheel = 2;
  idle();
  EXPECT_GT(view_.camera.zoom, 1.2);
  const model::Vec2 after = transform().to_field(cursor);
  EXPECT_NEAR(after.x(), before.x(), 1e-6);
  EXPECT_NEAR(after.y(), before.y(), 1e-6);
  press(view::keys::letter('I'));
  EXPECT_DOUBLE_EQ(view_.camera.zoom, 1.0);
}

// Shift+right drag measures instead of panning: the line runs from the press to the cursor,
// stays after the release (no field menu), and the next click on the pitch clears it.
TEST_F(HeadlessUi, ShiftRightDragMeasuresAndTheNextClickClearsIt) {
  const view::FieldCamera camera = view_.camera;
  ImGuiIO& io = renderer_->io();
  const model::Vec2 a = transform().to_screen({-10, 5}), b = transform().to_screen({10, -5});
  move_mouse(a.x(), a.y());
  io.KeyShift = true;
  io.MouseDown[1] = true;
  idle();
  for (int i = 1; i <= 4; ++i) move_mouse(a.x() + (b.x() - a.x()) * i / 4, a.y() + (b.y() - a.y()) * i / 4);
  io.MouseDown[1] = false;
  idle();
  io.KeyShift = false;
  idle();
  ASSERT_TRUE(view_.measure);
  const double pixel = 1.5 / transform().to_screen_length(1.0);  // ImGui snaps the cursor to whole pixels
  EXPECT_NEAR(view_.measure->from.x(), -10, pixel);
  EXPECT_NEAR(view_.measure->from.y(), 5, pixel);
  EXPECT_NEAR(view_.measure->to.x(), 10, pixel);
  EXPECT_NEAR(view_.measure->to.y(), -5, pixel);
  EXPECT_EQ(view_.camera, camera);  // no pan
  EXPECT_FALSE(ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel));  // no field menu
  const model::Vec2 grass = transform().to_screen({0, 30});
  click(grass.x(), grass.y());
  EXPECT_FALSE(view_.measure);
}

// Live, the pitch's right-click menu holds the referee's calls: a drop ball and a free kick for
// either side at the clicked point, cards for the selected player; each item asks the host to
// send its command (request_dispatch and the loopback tests take it from there). Not live, the
// menu has none of them.
TEST_F(HeadlessUi, LiveTheFieldMenuAsksForTheRefereesCallsAtTheClick) {
  ImGuiIO& io = renderer_->io();
  const model::Vec2 near = transform().to_screen({12, -8});
  const model::Vec2 s{std::floor(near.x()), std::floor(near.y())};  // ImGui floors the cursor
  const auto open_menu = [&] {
    move_mouse(s.x(), s.y());
    io.MouseDown[1] = true;
    idle();
    io.MouseDown[1] = false;
    idle(2);
  };
  const auto spot = [&](const std::string& label) -> const ui::MenuItemSpot* {
    for (const ui::MenuItemSpot& item : ui::field_menu_items())
      if (item.label == label) return &item;
    return nullptr;
  };
  const auto choose = [&](const std::string& label) {
    open_menu();
    const ui::MenuItemSpot* item = spot(label);
    EXPECT_TRUE(item) << "no item " << label;
    std::optional<std::string> command;
    if (!item) return command;
    move_mouse(item->x, item->y);
    io.MouseDown[0] = true;
    command = renderer_->frame(view_, *source_, status_).referee_command;
    io.MouseDown[0] = false;
    if (!command) command = renderer_->frame(view_, *source_, status_).referee_command;
    idle();
    return command;
  };
  open_menu();
  ASSERT_FALSE(ui::field_menu_items().empty()) << "the right click opened no menu";
  EXPECT_FALSE(spot("Drop ball here")) << "referee calls while not live";
  move_mouse(5, 5);  // away: the menu closes
  io.MouseDown[0] = true;
  idle();
  io.MouseDown[0] = false;
  idle(2);

  status_.live = true;
  view_.selected.reset();
  const model::Vec2 at = transform().to_field(s);
  const auto expect = [&](view::RefereeCall call, std::optional<model::PlayerRef> player) {
    const auto command = view::referee_command(call, at, player);
    EXPECT_TRUE(command) << "no command to compare with";
    return command;
  };
  EXPECT_EQ(choose("Drop ball here"), expect(view::RefereeCall::DropBall, std::nullopt));
  EXPECT_EQ(choose("Free kick left here"), expect(view::RefereeCall::FreeKickLeft, std::nullopt));
  EXPECT_EQ(choose("Free kick right here"), expect(view::RefereeCall::FreeKickRight, std::nullopt));
  open_menu();
  const ui::MenuItemSpot* card = spot("Yellow card (select a player)");
  ASSERT_TRUE(card);
  EXPECT_FALSE(card->enabled) << "a card needs a player";
  move_mouse(5, 5);
  io.MouseDown[0] = true;
  idle();
  io.MouseDown[0] = false;
  idle(2);
  const model::PlayerRef nine{model::Side::Right, 9};
  view_.selected = nine;
  EXPECT_EQ(choose("Yellow card to r9"), expect(view::RefereeCall::YellowCard, nine));
  EXPECT_EQ(choose("Red card to r9"), expect(view::RefereeCall::RedCard, nine));
}

}  // namespace
}  // namespace fieldlens
