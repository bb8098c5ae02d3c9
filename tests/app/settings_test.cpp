#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "app/gui/settings.h"
#include "app/view/belief_errors.h"

namespace fieldlens::gui {
namespace {

TEST(Settings, RoundTripsThroughJson) {
  Settings s;
  s.window_width = 1600;
  s.window_height = 900;
  s.show_stamina = true;
  s.overlays.set(view::Overlay::Heatmap, true);
  s.d_unit = 5;
  s.show_side_panel = false;
  s.side_panel_width = 450;
  add_recent(s, "/logs/a.rcg.gz");
  add_recent(s, "/logs/b.rcg");
  add_recent(s, "/logs/a.rcg.gz");  // moves to the front, no duplicate
  ASSERT_EQ(s.recent_files, (std::vector<std::string>{"/logs/a.rcg.gz", "/logs/b.rcg"}));
  std::string warning;
  EXPECT_EQ(settings_from_json(settings_to_json(s), &warning), s);
  EXPECT_TRUE(warning.empty());
}

TEST(Settings, OverlayOptionsRoundTripAndOddValuesAreClamped) {
  Settings s;
  s.overlay_options.heatmap_field = view::HeatmapField::Defensive;
  s.overlay_options.log_scale = false;
  s.overlay_options.opacity = 0.5;
  s.overlay_options.contour_levels = {0.002, 0.05, 0.2};
  s.overlay_options.gradient_spacing = 8;
  s.overlay_options.trail_length = 120;
  s.show_model_panel = true;
  s.show_analysis_panel = true;
  std::string warning;
  EXPECT_EQ(settings_from_json(settings_to_json(s), &warning), s);
  EXPECT_TRUE(warning.empty());
  s.overlay_options.heatmap_field = view::HeatmapField::Xg;  // "xg" in the file
  EXPECT_EQ(settings_from_json(settings_to_json(s), &warning), s);
  EXPECT_NE(settings_to_json(s).find("\"xg\""), std::string::npos);
  const Settings odd = settings_from_json(
      R"({"overlay_options": {"opacity": 7, "gradient_spacing": 0, "contour_levels": [0.1, "x", 3, -1], "log_scale": "yes", "trail_length": 100000}})",
      &warning);
  EXPECT_DOUBLE_EQ(odd.overlay_options.opacity, 1.0);
  EXPECT_DOUBLE_EQ(odd.overlay_options.gradient_spacing, 1.0);
  EXPECT_EQ(odd.overlay_options.trail_length, 300);
  EXPECT_EQ(odd.overlay_options.contour_levels, std::vector<double>{0.1});
  EXPECT_TRUE(odd.overlay_options.log_scale);  // the default: "yes" is not a bool
  EXPECT_FALSE(warning.empty());
}

// The Agent panel's state (levels, every player, the strip's object) is kept between runs.
TEST(Settings, TheAgentPanelsChoicesRoundTripAndReachTheView) {
  Settings s;
  s.show_agent_panel = false;
  s.agent_levels = 0x5u;
  s.agent_every_player = true;
  s.belief_object = 13;
  const Settings back = settings_from_json(settings_to_json(s));
  EXPECT_EQ(back, s);
  view::ViewState v;
  apply_settings(back, v);
  EXPECT_FALSE(v.show_agent_panel);
  EXPECT_EQ(v.agent_levels, 0x5u);
  EXPECT_TRUE(v.agent_every_player);
  EXPECT_EQ(v.belief_object, 13);
  v.agent_levels = 0x30u;
  v.belief_object = 1;
  Settings kept;
  remember_view(v, 0, 0, kept);
  EXPECT_EQ(kept.agent_levels, 0x30u);
  EXPECT_EQ(kept.belief_object, 1);
  std::string warning;
  const Settings odd = settings_from_json(R"({"agent": {"belief_object": 999, "levels": "all"}})", &warning);
  EXPECT_EQ(odd.belief_object, view::kBeliefObjects - 1);
  EXPECT_EQ(odd.agent_levels, 0xffffffffu);
  EXPECT_NE(warning.find("'levels'"), std::string::npos) << warning;
  // Numbers an integer cannot hold are the wrong type, not a wrapped or undefined value.
  warning.clear();
  const Settings huge = settings_from_json(
      R"({"agent": {"levels": -1, "belief_object": 1e20}, "window": {"width": 1e300, "height": -5e18}})", &warning);
  EXPECT_EQ(huge.agent_levels, 0xffffffffu);
  EXPECT_EQ(huge.belief_object, 0);
  EXPECT_EQ(huge.window_width, Settings{}.window_width);
  EXPECT_EQ(huge.window_height, Settings{}.window_height);
  for (const char* key : {"'levels'", "'belief_object'", "'width'", "'height'"})
    EXPECT_NE(warning.find(key), std::string::npos) << key << ": " << warning;
}

TEST(Settings, BrokenOrOddFilesGiveDefaultsAndAWarning) {
  std::string warning;
  EXPECT_EQ(settings_from_json("{ not json", &warning), Settings{});
  EXPECT_FALSE(warning.empty());
  warning.clear();
  const Settings odd = settings_from_json(R"({"window": {"width": 5, "height": "tall"}, "recent_files": [1, "x"]})", &warning);
  EXPECT_EQ(odd.recent_files, std::vector<std::string>{"x"});
  EXPECT_FALSE(warning.empty());  // "tall" is not a number
}

TEST(Settings, RecentListIsCapped) {
  Settings s;
  for (int i = 0; i < 25; ++i) add_recent(s, std::string("f").append(std::to_string(i)));
  EXPECT_EQ(s.recent_files.size(), kMaxRecent);
  EXPECT_EQ(s.recent_files.front(), "f24");
}

// A file name is bytes (Latin-1 "caf\xe9.rcg"): saving must not throw (nlohmann's dump does on
// non-UTF-8), and a path JSON cannot hold is left out rather than saved as another path.
TEST(Settings, ARecentPathThatIsNotUtf8IsLeftOutNotAThrow) {
  Settings s;
  add_recent(s, "/logs/ok.rcg");
  add_recent(s, "/logs/caf\xe9.rcg");
  std::string json;
  ASSERT_NO_THROW(json = settings_to_json(s));
  std::string warning;
  EXPECT_EQ(settings_from_json(json, &warning).recent_files, std::vector<std::string>{"/logs/ok.rcg"});
  EXPECT_TRUE(warning.empty()) << warning;
}

TEST(Settings, LivesUnderXdgConfigHomeAndSavesThere) {
  const auto dir = std::filesystem::temp_directory_path() / ("fieldlens-settings-" + std::to_string(::getpid()));
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  EXPECT_EQ(settings_path(), dir / "fieldlens" / "settings.json");
  Settings s;
  s.window_width = 1024;
  ASSERT_TRUE(save_settings(settings_path(), s));
  EXPECT_EQ(load_settings(settings_path()).window_width, 1024);
  std::filesystem::remove_all(dir);
}

// A first run (no file, or a file from before the overlays were saved) opens with the
// analysis on and the ball holder selected; a user who turned an overlay off keeps that.
TEST(Settings, TheAnalysisIsOnUntilTheUserTurnsItOff) {
  const Settings first = settings_from_json("{}");
  EXPECT_TRUE(first.overlays[view::Overlay::Heatmap]);
  EXPECT_TRUE(first.overlays[view::Overlay::Arcs]);
  EXPECT_TRUE(first.overlays[view::Overlay::Decisions]);
  EXPECT_FALSE(first.overlays[view::Overlay::Zones]);
  EXPECT_EQ(load_settings("/nonexistent/fieldlens/settings.json").overlays, view::opening_overlays());
  view::ViewState opened;
  apply_settings(first, opened);
  EXPECT_TRUE(opened.auto_select);
  EXPECT_EQ(opened.overlays, view::opening_overlays());

  Settings off = first;
  off.overlays = view::OverlaySet{};
  const Settings reread = settings_from_json(settings_to_json(off));
  EXPECT_EQ(reread.overlays, view::OverlaySet{}) << settings_to_json(off);
  // A file that names only some overlays: those it names as it says, the others default.
  const Settings partial = settings_from_json(R"({"overlays": {"heatmap": false, "zones": true}})");
  EXPECT_FALSE(partial.overlays[view::Overlay::Heatmap]);
  EXPECT_TRUE(partial.overlays[view::Overlay::Zones]);
  EXPECT_TRUE(partial.overlays[view::Overlay::Arcs]);
}

// What the window starts its view with and keeps of it at close: the same fields both ways,
// and the window's size only when known.
TEST(Settings, TheViewStartsFromThemAndTheyKeepTheViewAtClose) {
  Settings s;
  s.show_stamina = true;
  s.show_inspector = false;
  s.overlays.set(view::Overlay::Zones, true);
  s.d_unit = 4;
  s.overlay_options.opacity = 0.3;
  s.show_model_panel = true;
  s.show_analysis_panel = true;
  s.show_side_panel = false;
  s.side_panel_width = 410;
  view::ViewState view;
  apply_settings(s, view);
  EXPECT_FALSE(view.show_side_panel);
  EXPECT_DOUBLE_EQ(view.side_panel_width, 410);
  EXPECT_TRUE(view.show_stamina);
  EXPECT_FALSE(view.show_inspector);
  EXPECT_TRUE(view.overlays[view::Overlay::Zones]);
  EXPECT_DOUBLE_EQ(view.params.d_unit, 4);
  EXPECT_DOUBLE_EQ(view.overlay_options.opacity, 0.3);
  EXPECT_TRUE(view.show_model_panel);
  EXPECT_TRUE(view.show_analysis_panel);

  Settings kept;
  remember_view(view, 0, 700, kept);  // size unknown: the settings keep theirs
  EXPECT_EQ(kept.window_width, Settings{}.window_width);
  EXPECT_EQ(kept.window_height, Settings{}.window_height);
  EXPECT_EQ(kept, s);
  view.params.d_unit = 7;
  remember_view(view, 1500, 900, kept);
  EXPECT_EQ(kept.window_width, 1500);
  EXPECT_EQ(kept.window_height, 900);
  EXPECT_DOUBLE_EQ(kept.d_unit, 7);
}

}  // namespace
}  // namespace fieldlens::gui
