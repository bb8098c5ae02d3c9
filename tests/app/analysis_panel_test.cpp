// The Analysis panel headless, on a real corpus game: its picture (the shot list, the
// figures, the reliability diagram and the S distribution) against a golden, and a click on a
// shot row asking for the jump to that kick. Regenerate the golden (then LOOK at it) with
//   FIELDLENS_UPDATE_GOLDENS=1 ./app_render_tests --gtest_filter='AnalysisPanel*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "imgui.h"

#include "app/headless/headless_renderer.h"
#include "app/ui/panels.h"
#include "app/view/shot_analysis.h"
#include "app/view/shot_jump.h"
#include "app/view/timeline_source.h"
#include "monitor/rcg_reader.h"
#include "golden_check.h"

namespace fieldlens {
namespace {

constexpr int kWidth = 1280, kHeight = 1000;

class AnalysisPanel : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path log = std::filesystem::path(FIELDLENS_FIXTURES_DIR) / "corpus/corpus01_v6.rcg.gz";
    if (!std::filesystem::exists(log)) GTEST_SKIP() << "corpus fixture missing: " << log;
    log_ = log.string();
    loaded_ = monitor::load_rcg_file(log_).timeline;
    ASSERT_FALSE(loaded_->empty());
    source_ = std::make_unique<view::TimelineSource>(loaded_);
    analysis_.update(loaded_, log_, 1.0, false);
    ASSERT_TRUE(analysis_.wait(20000));
    ASSERT_NE(analysis_.open_log(), nullptr);
    std::string error;
    renderer_ = headless::HeadlessRenderer::create(kWidth, kHeight, error);
    if (!renderer_) GTEST_SKIP() << "no headless EGL here: " << error;
    status_.source_label = "golden";
    status_.analysis = &analysis_;
    view_.show_inspector = false;
    view_.show_analysis_panel = true;
    view_.side_panel_width = 440;
  }
  view::UiRequests idle() { return renderer_->frame(view_, *source_, status_); }

  std::string log_;
  std::shared_ptr<monitor::Timeline> loaded_;
  std::unique_ptr<view::TimelineSource> source_;
  view::ShotAnalysis analysis_;
  std::unique_ptr<headless::HeadlessRenderer> renderer_;
  view::ViewState view_;
  view::FrameStatus status_;
};

headless::Image crop(const headless::Image& image, int x, int y, int width, int height) {
  headless::Image out;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (int row = 0; row < height; ++row)
    std::copy_n(&image.rgba[(static_cast<std::size_t>(y + row) * image.width + x) * 4], width * 4,
                &out.rgba[static_cast<std::size_t>(row) * width * 4]);
  return out;
}

// Only the side panel: the field beside it is other tests' (and other work's) business.
TEST_F(AnalysisPanel, ThePanelWithItsReliabilityDiagramMatchesTheGolden) {
  const headless::Image frame = renderer_->render(view_, *source_, status_, 3);
  const auto& p = renderer_->renderer().side_panel_rect();
  ASSERT_GT(p[2], 400);
  const headless::Image panel =
      crop(frame, static_cast<int>(p[0]), static_cast<int>(p[1]), static_cast<int>(p[2]), static_cast<int>(p[3]));
  check_golden("analysis_panel_corpus01", panel, WhenAbsent::Write);
}

// A click on a shot row is a request for that shot (its log, show, cycle and shooter, the
// heatmap on); carried out, the view stands at the kick with the shooter selected.
TEST_F(AnalysisPanel, AClickOnAShotAsksForTheJumpToItsKick) {
  idle();
  idle();
  const ui::AnalysisPanelLayout& rows = ui::analysis_panel_layout();
  ASSERT_GT(rows.rows, 0u) << "no shot row drawn";
  const auto held = analysis_.open_log();
  const analysis::ShotRow& shot = held->rows[static_cast<std::size_t>(rows.first_row)];
  ImGuiIO& io = renderer_->io();
  io.MousePos = ImVec2(rows.x + 10, rows.y + rows.row_height / 2);
  idle();
  io.MouseDown[0] = true;
  EXPECT_FALSE(idle().show_shot);
  io.MouseDown[0] = false;
  const view::UiRequests requests = idle();
  ASSERT_TRUE(requests.show_shot);
  const view::ShotJump& jump = *requests.show_shot;
  EXPECT_EQ(jump.file, log_);
  EXPECT_EQ(jump.cycle, shot.cycle);
  EXPECT_EQ(jump.show, shot.show);
  EXPECT_EQ(jump.shooter, (model::PlayerRef{shot.side == 'l' ? model::Side::Left : model::Side::Right, shot.unum}));
  EXPECT_TRUE(jump.heatmap);
  EXPECT_FALSE(idle().show_shot);  // once

  ASSERT_TRUE(view::jump_to_shot(view_, *source_, jump));
  idle();
  EXPECT_EQ(source_->cycle(view_.current), shot.cycle);
  EXPECT_EQ(view_.selected, jump.shooter);
  EXPECT_TRUE(view_.overlays[view::Overlay::Heatmap]);
  EXPECT_TRUE(renderer_->renderer().last_heatmap_inputs()) << "the heatmap was not drawn";
}

// Apply puts the fitted d_unit into the parameters every overlay reads.
TEST_F(AnalysisPanel, ApplySetsEveryOverlaysDUnitToTheFittedOne) {
  idle();
  idle();
  const ui::AnalysisPanelLayout& layout = ui::analysis_panel_layout();
  ASSERT_TRUE(layout.apply) << "no Apply button drawn";
  const double fitted = analysis_.open_log()->summary.fit.d_unit;
  ASSERT_NE(fitted, view_.params.d_unit);
  ImGuiIO& io = renderer_->io();
  io.MousePos = ImVec2(layout.apply_x, layout.apply_y);
  idle();
  io.MouseDown[0] = true;
  idle();
  io.MouseDown[0] = false;
  idle();
  EXPECT_EQ(view_.params.d_unit, fitted);
  EXPECT_EQ(view::model_params(view_).d_unit, fitted);
}

// File > Analyse folder: the browser opens on the working folder, and Enter (or Analyse)
// asks for that folder's analysis.
TEST_F(AnalysisPanel, AnalyseFolderAsksForTheFolderTheBrowserShows) {
  view_.show_analyse_folder_dialog = true;
  idle();
  idle();
  // A click into the path field (the dialog: 560 wide, centred, 120 from the top; the field
  // under the title bar and the prompt line), then Enter.
  ImGuiIO& io = renderer_->io();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float title = ImGui::GetFontSize() + 2 * style.FramePadding.y;
  const float field_y = 120 + title + style.WindowPadding.y + ImGui::GetTextLineHeightWithSpacing() +
                        ImGui::GetFrameHeight() / 2;
  io.MousePos = ImVec2(kWidth / 2.0f, field_y);
  idle();
  io.MouseDown[0] = true;
  idle();
  io.MouseDown[0] = false;
  idle();
  io.KeysDown[io.KeyMap[ImGuiKey_Enter]] = true;
  view::UiRequests requests;
  for (int i = 0; i < 3 && !requests.analyse_folder; ++i) requests = idle();
  io.KeysDown[io.KeyMap[ImGuiKey_Enter]] = false;
  idle();
  ASSERT_TRUE(requests.analyse_folder) << "dialog open: " << view_.show_analyse_folder_dialog;
  EXPECT_EQ(*requests.analyse_folder, std::filesystem::current_path().string());
  EXPECT_FALSE(view_.show_analyse_folder_dialog);
}

}  // namespace
}  // namespace fieldlens
