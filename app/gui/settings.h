#pragma once
// What the window remembers between runs, as JSON in $XDG_CONFIG_HOME/fieldlens/settings.json
// (default ~/.config/fieldlens/). A missing or broken file gives the defaults.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/view/view_state.h"

namespace fieldlens::gui {

struct Settings {
  int window_width = 1280;
  int window_height = 800;
  bool show_stamina = false;
  bool show_inspector = true;
  bool show_side_panel = true;
  double side_panel_width = 320;
  view::OverlaySet overlays = view::opening_overlays();  // an overlay the file does not name keeps its default
  double d_unit = 1.0;
  view::OverlayOptions overlay_options;
  bool show_model_panel = false;
  bool show_analysis_panel = false;
  // The Agent panel: shown, its level check boxes (librcsc's bits), every player's shapes, the
  // belief-error strip's object.
  bool show_agent_panel = true;
  std::uint32_t agent_levels = 0xffffffffu;
  bool agent_every_player = false;
  int belief_object = 0;
  std::vector<std::string> recent_files;  // newest first, at most kMaxRecent
  bool operator==(const Settings&) const = default;
};

inline constexpr std::size_t kMaxRecent = 10;

std::filesystem::path settings_path();
Settings load_settings(const std::filesystem::path& path, std::string* warning = nullptr);
bool save_settings(const std::filesystem::path& path, const Settings& settings, std::string* error = nullptr);
void add_recent(Settings& settings, const std::string& path);

// What the view starts with from the settings (and the ball holder selected: auto-select of
// the player nearest the ball, the opening state like the first show, not a saved choice), and what the settings keep of it when the
// window closes (with the window's size, unless it is not known: width or height 0).
void apply_settings(const Settings& settings, view::ViewState& view);
void remember_view(const view::ViewState& view, int window_width, int window_height, Settings& settings);

std::string settings_to_json(const Settings& settings);
Settings settings_from_json(const std::string& text, std::string* warning = nullptr);

}  // namespace fieldlens::gui
