// View > Model parameters: the model's tunables (model::ModelParams) and how the overlays are
// drawn (view::OverlayOptions). The panel only edits the view state; the frame rebuilds the
// heatmap inputs, decisions, trust links and arrows from it, so all follow at once.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "imgui.h"

#include "app/view/heatmap_fields.h"
#include "app/ui/panels.h"

namespace fieldlens::ui {
namespace {

// "0.01, 0.1" <-> the levels; what does not parse as a number in (0, 1) is dropped.
std::string levels_text(const std::vector<double>& levels) {
  std::string text;
  for (const double v : levels) {
    char item[32];
    std::snprintf(item, sizeof item, "%s%g", text.empty() ? "" : ", ", v);
    text += item;
  }
  return text;
}

std::vector<double> parse_levels(const char* text) {
  std::vector<double> levels;
  const char* p = text;
  while (*p) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    if (std::isfinite(v) && v > 0 && v < 1 && levels.size() < 8) levels.push_back(v);
    p = end;
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  return levels;
}

void model_section(view::ViewState& view) {
  model::ModelParams& p = view.params;
  ImGui::Checkbox("xi: opponents in the shot triangle", &p.xi_triangle_rule);
  ImGui::Checkbox("xi: opponents pressing", &p.xi_press_rule);
  float press = static_cast<float>(p.press_radius);
  if (ImGui::SliderFloat("press radius (m)", &press, 0.0f, 10.0f, "%.2f")) p.press_radius = press;
  float threshold = static_cast<float>(p.shoot_threshold);
  if (ImGui::SliderFloat("shoot threshold", &threshold, 0.001f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic))
    p.shoot_threshold = threshold;
  float d_unit = static_cast<float>(view.params.d_unit);
  if (ImGui::SliderFloat("d unit (m)", &d_unit, 0.1f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic))
    view.params.d_unit = d_unit;
  // Believe(d) = 1 / d^2 >= threshold  <=>  d <= 1 / sqrt(threshold): edit it as that distance.
  float trust_m = static_cast<float>(1.0 / std::sqrt(p.trust_threshold));
  if (ImGui::SliderFloat("trust distance (m)", &trust_m, 1.0f, 120.0f, "%.1f")) p.trust_threshold = 1.0 / (trust_m * trust_m);
  ImGui::SameLine();
  ImGui::TextDisabled("(Believe >= %.2g)", p.trust_threshold);
  bool override_f = p.kick_override.has_value();
  if (ImGui::Checkbox("override f / f_max", &override_f))
    p.kick_override = override_f ? std::optional<model::KickAbility>(model::KickAbility{}) : std::nullopt;
  if (p.kick_override) {
    float f = static_cast<float>(p.kick_override->f), f_max = static_cast<float>(p.kick_override->f_max);
    if (ImGui::SliderFloat("f", &f, 0.0f, 2.0f, "%.3f")) p.kick_override->f = std::min<double>(f, p.kick_override->f_max);
    if (ImGui::SliderFloat("f_max", &f_max, 0.001f, 2.0f, "%.3f")) {
      p.kick_override->f_max = f_max;
      p.kick_override->f = std::min(p.kick_override->f, p.kick_override->f_max);
    }
  }
  if (ImGui::Button("Model defaults")) view.params = model::ModelParams{};
}

void overlay_section(view::ViewState& view) {
  view::OverlayOptions& o = view.overlay_options;
  int field = static_cast<int>(o.heatmap_field);
  ImGui::TextUnformatted("heatmap");
  ImGui::SameLine();
  for (const view::HeatmapFieldName& f : view::kHeatmapFields) {
    if (f.field != view::kHeatmapFields[0].field) ImGui::SameLine();
    ImGui::RadioButton(std::string(f.label).c_str(), &field, static_cast<int>(f.field));
  }
  o.heatmap_field = static_cast<view::HeatmapField>(field);
  ImGui::Checkbox("log scale", &o.log_scale);
  ImGui::SameLine();
  float opacity = static_cast<float>(o.opacity);
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("opacity", &opacity, 0.0f, 1.0f, "%.2f")) o.opacity = opacity;
  char levels[128];
  const std::string text = levels_text(o.contour_levels);
  std::snprintf(levels, sizeof levels, "%s", text.c_str());
  if (ImGui::InputText("contours", levels, sizeof levels, ImGuiInputTextFlags_EnterReturnsTrue))
    o.contour_levels = parse_levels(levels);
  ImGui::SameLine();
  ImGui::TextDisabled("(+ shoot threshold)");
  float spacing = static_cast<float>(o.gradient_spacing);
  if (ImGui::SliderFloat("arrow spacing (m)", &spacing, 1.0f, 20.0f, "%.1f")) o.gradient_spacing = spacing;
}

}  // namespace

void model_params_section(view::ViewState& view) {
  ImGui::PushItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x * 0.45f));
  model_section(view);
  ImGui::Separator();
  overlay_section(view);
  ImGui::PopItemWidth();
}

}  // namespace fieldlens::ui
