#include "app/view/heatmap_fields.h"
#include "app/gui/settings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/view/belief_errors.h"
#include "text/safe_json.h"
#include "text/safe_text.h"

namespace fieldlens::gui {

std::filesystem::path settings_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  std::filesystem::path base;
  if (xdg && *xdg) {
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    base = std::filesystem::path(home && *home ? home : ".") / ".config";
  }
  return base / "fieldlens" / "settings.json";
}

std::string settings_to_json(const Settings& s) {
  nlohmann::json j;
  j["window"] = {{"width", s.window_width}, {"height", s.window_height}};
  j["show_stamina"] = s.show_stamina;
  j["show_inspector"] = s.show_inspector;
  j["side_panel"] = {{"shown", s.show_side_panel}, {"width", s.side_panel_width}};
  j["d_unit"] = s.d_unit;
  nlohmann::json overlays = nlohmann::json::object();
  for (std::size_t i = 0; i < view::kOverlayNames.size(); ++i)
    overlays[std::string(view::kOverlayNames[i])] = s.overlays.on[i];
  j["overlays"] = overlays;
  const view::OverlayOptions& o = s.overlay_options;
  j["overlay_options"] = {{"heatmap_field", std::string(view::heatmap_field_key(o.heatmap_field))},
                          {"log_scale", o.log_scale},
                          {"opacity", o.opacity},
                          {"contour_levels", o.contour_levels},
                          {"gradient_spacing", o.gradient_spacing},
                          {"trail_length", o.trail_length}};
  j["show_model_panel"] = s.show_model_panel;
  j["show_analysis_panel"] = s.show_analysis_panel;
  j["agent"] = {{"shown", s.show_agent_panel},
                {"levels", s.agent_levels},
                {"every_player", s.agent_every_player},
                {"belief_object", s.belief_object}};
  // JSON holds UTF-8 only: a path that is not (a Latin-1 file name) cannot round-trip, so
  // it is left out rather than saved as a different, U+FFFD-repaired path.
  nlohmann::json recent = nlohmann::json::array();
  for (const std::string& f : s.recent_files)
    if (text::is_valid_utf8(f)) recent.push_back(f);
  j["recent_files"] = std::move(recent);
  return text::json_dump(j, 2);
}

namespace {

// One field, or the fallback (and a warning) when it has the wrong type: a bad field never
// costs the others.
// An integer field from a number that does not fit (1e20, -1 for an unsigned) is the wrong type
// too: converting it would be undefined or would wrap.
template <typename T>
bool fits(const nlohmann::json& value) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (value.is_number_float()) {
      const double v = value.get<double>();
      return std::isfinite(v) && v >= static_cast<double>(std::numeric_limits<T>::min()) &&
             v <= static_cast<double>(std::numeric_limits<T>::max());
    }
    if (value.is_number_unsigned()) return value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    if (value.is_number_integer()) {
      const auto v = value.get<std::int64_t>();
      return v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
             (v < 0 || static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(std::numeric_limits<T>::max()));
    }
  }
  return true;
}

template <typename T>
T field(const nlohmann::json& object, const char* key, T fallback, std::string& warnings) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  try {
    if (fits<T>(*it)) return it->get<T>();
  } catch (const nlohmann::json::exception&) {
  }
  warnings += std::string(warnings.empty() ? "" : "; ") + "'" + key + "' has the wrong type";
  return fallback;
}

}  // namespace

Settings settings_from_json(const std::string& text, std::string* warning) {
  Settings s;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    if (warning) *warning = "settings are not a JSON object; using the defaults";
    return s;
  }
  std::string w;
  if (auto win = j.find("window"); win != j.end() && win->is_object()) {
    s.window_width = std::clamp(field(*win, "width", s.window_width, w), 320, 8192);
    s.window_height = std::clamp(field(*win, "height", s.window_height, w), 240, 8192);
  }
  s.show_stamina = field(j, "show_stamina", s.show_stamina, w);
  s.show_inspector = field(j, "show_inspector", s.show_inspector, w);
  if (auto side = j.find("side_panel"); side != j.end() && side->is_object()) {
    s.show_side_panel = field(*side, "shown", s.show_side_panel, w);
    s.side_panel_width = std::clamp(field(*side, "width", s.side_panel_width, w), 100.0, 4096.0);
  }
  s.d_unit = std::clamp(field(j, "d_unit", s.d_unit, w), 0.01, 100.0);
  if (auto o = j.find("overlays"); o != j.end() && o->is_object())
    for (std::size_t i = 0; i < view::kOverlayNames.size(); ++i)
      s.overlays.on[i] = field(*o, std::string(view::kOverlayNames[i]).c_str(), s.overlays.on[i], w);
  if (auto o = j.find("overlay_options"); o != j.end() && o->is_object()) {
    view::OverlayOptions& out = s.overlay_options;
    const std::string field_name = field(*o, "heatmap_field", std::string("shooting"), w);
    out.heatmap_field = view::heatmap_field_from_key(field_name).value_or(view::HeatmapField::ShootingSuccess);
    out.log_scale = field(*o, "log_scale", out.log_scale, w);
    out.opacity = std::clamp(field(*o, "opacity", out.opacity, w), 0.0, 1.0);
    out.gradient_spacing = std::clamp(field(*o, "gradient_spacing", out.gradient_spacing, w), 1.0, 20.0);
    out.trail_length = std::clamp(field(*o, "trail_length", out.trail_length, w), 5, 300);  // the View menu's range
    if (auto l = o->find("contour_levels"); l != o->end() && l->is_array()) {
      out.contour_levels.clear();
      for (const auto& v : *l)
        if (v.is_number() && v.get<double>() > 0 && v.get<double>() < 1 && out.contour_levels.size() < 8)
          out.contour_levels.push_back(v.get<double>());
    }
  }
  s.show_model_panel = field(j, "show_model_panel", s.show_model_panel, w);
  s.show_analysis_panel = field(j, "show_analysis_panel", s.show_analysis_panel, w);
  if (auto a = j.find("agent"); a != j.end() && a->is_object()) {
    s.show_agent_panel = field(*a, "shown", s.show_agent_panel, w);
    s.agent_levels = field(*a, "levels", s.agent_levels, w);
    s.agent_every_player = field(*a, "every_player", s.agent_every_player, w);
    s.belief_object = std::clamp(field(*a, "belief_object", s.belief_object, w), 0, view::kBeliefObjects - 1);
  }
  if (auto r = j.find("recent_files"); r != j.end() && r->is_array())
    for (const auto& f : *r)
      if (f.is_string() && s.recent_files.size() < kMaxRecent) s.recent_files.push_back(f.get<std::string>());
  if (!w.empty() && warning) *warning = "settings: " + w + "; using the defaults for those";
  return s;
}

Settings load_settings(const std::filesystem::path& path, std::string* warning) {
  std::ifstream in(path);
  if (!in) return Settings{};
  std::stringstream text;
  text << in.rdbuf();
  std::string w;
  Settings s = settings_from_json(text.str(), &w);
  if (!w.empty() && warning) *warning = path.string() + ": " + w;
  return s;
}

bool save_settings(const std::filesystem::path& path, const Settings& settings, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path);
  if (!out) {
    if (error) *error = "cannot write " + path.string();
    return false;
  }
  out << settings_to_json(settings) << '\n';
  return static_cast<bool>(out);
}

void apply_settings(const Settings& settings, view::ViewState& view) {
  view.show_stamina = settings.show_stamina;
  view.show_inspector = settings.show_inspector;
  view.show_side_panel = settings.show_side_panel;
  view.side_panel_width = settings.side_panel_width;
  view.overlays = settings.overlays;
  view.params.d_unit = settings.d_unit;
  view.overlay_options = settings.overlay_options;
  view.show_model_panel = settings.show_model_panel;
  view.show_analysis_panel = settings.show_analysis_panel;
  view.show_agent_panel = settings.show_agent_panel;
  view.agent_levels = settings.agent_levels;
  view.agent_every_player = settings.agent_every_player;
  view.belief_object = settings.belief_object;
  view.auto_select = true;
  view.auto_select_side.reset();
}

void remember_view(const view::ViewState& view, int window_width, int window_height, Settings& settings) {
  if (window_width > 0 && window_height > 0) {
    settings.window_width = window_width;
    settings.window_height = window_height;
  }
  settings.show_stamina = view.show_stamina;
  settings.show_inspector = view.show_inspector;
  settings.show_side_panel = view.show_side_panel;
  settings.side_panel_width = view.side_panel_width;
  settings.overlays = view.overlays;
  settings.d_unit = view.params.d_unit;
  settings.overlay_options = view.overlay_options;
  settings.show_model_panel = view.show_model_panel;
  settings.show_analysis_panel = view.show_analysis_panel;
  settings.show_agent_panel = view.show_agent_panel;
  settings.agent_levels = view.agent_levels;
  settings.agent_every_player = view.agent_every_player;
  settings.belief_object = view.belief_object;
}

void add_recent(Settings& settings, const std::string& path) {
  auto& r = settings.recent_files;
  r.erase(std::remove(r.begin(), r.end(), path), r.end());
  r.insert(r.begin(), path);
  if (r.size() > kMaxRecent) r.resize(kMaxRecent);
}

}  // namespace fieldlens::gui
