// The side panel's Analysis section (issue 16): the shots of the open log or of a folder
// (File > Analyse folder) and how well S separates their goals: the summary, the fitted
// d_unit (Apply puts it in every overlay's parameters), the baselines side by side, the
// reliability diagram and the S distribution of goals and non-goals, drawn with ImGui's draw
// list. A click on a shot asks the host to jump there (UiRequests::show_shot).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "imgui.h"

#include "app/ui/panels.h"
#include "app/view/shot_analysis.h"
#include "text/safe_text.h"

namespace fieldlens::ui {
namespace {

AnalysisPanelLayout g_layout;  // the last frame's, for tests (analysis_panel_layout())

constexpr ImU32 kGoal = IM_COL32(255, 170, 40, 255), kNoGoal = IM_COL32(120, 170, 230, 255);
constexpr double kLogLo = -5.0;  // the reliability bins' range: 1e-5 .. 1

std::string figure(double v, const char* format = "%.3f") {
  if (!std::isfinite(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// A log10 position in [kLogLo, 0] of `v` as a share of the plot (0 for v <= 1e-5).
float log_share(double v) {
  if (!(v > 0)) return 0.0f;
  return static_cast<float>(std::clamp((std::log10(v) - kLogLo) / -kLogLo, 0.0, 1.0));
}

void note(const char* text) {  // a dim line, wrapped to the panel
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

void progress_and_failures(const view::AnalysisResult* result, const view::AnalysisProgress& progress) {
  if (progress.running) {
    if (progress.files_total > 1)
      ImGui::Text("analysing: %zu/%zu files, %zu shots", progress.files_done, progress.files_total, progress.shots);
    else
      ImGui::TextDisabled("finding the shots ...");
  }
  if (!result || result->failures.empty()) return;
  ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%zu failed (the others are analysed):", result->failures.size());
  for (const std::string& f : result->failures) ImGui::BulletText("%s", text::terminal_safe(f).c_str());
}

// The figures of `analyse`: S's own, the fit with its Apply, then each model side by side.
void summary(view::ViewState& view, const view::AnalysisResult& r) {
  const model::Calibration& c = r.summary;
  ImGui::Text("%d shots, %d goals in %zu game%s (S at d_unit %g m)", c.shots, c.goals, r.games.size(),
              r.games.size() == 1 ? "" : "s", r.d_unit);
  ImGui::Text("S: Brier %s, threshold S >= %s", figure(c.brier, "%.4f").c_str(),
              figure(c.threshold.threshold, "%.4g").c_str());
  ImGui::Text("fitted d_unit %s m", figure(c.fit.d_unit).c_str());
  if (std::isfinite(c.fit.d_unit) && c.fit.d_unit > 0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Apply")) view.params.d_unit = c.fit.d_unit;
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    g_layout.apply = true;
    g_layout.apply_x = (min.x + max.x) / 2, g_layout.apply_y = (min.y + max.y) / 2;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("every overlay's d unit set to the fitted %.3f m", c.fit.d_unit);
    if (c.fit.d_unit >= 999) note("(the search's upper bound: S fits best with d all but ignored)");
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("##models", 3, flags)) return;
  ImGui::TableSetupColumn("model", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("AUC");
  ImGui::TableSetupColumn("log loss");
  ImGui::TableHeadersRow();
  const auto row = [](const char* name, double auc, double log_loss) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(figure(auc).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(figure(log_loss, "%.4f").c_str());
  };
  row("S", c.auc, c.log_loss);
  for (const char* name : {"distance", "distance_angle", "log_s", "xg"}) {
    const auto it = c.baselines.find(name);
    if (it != c.baselines.end()) row(name, it->second.auc, it->second.log_loss);
  }
  ImGui::EndTable();
  if (r.games.size() < 2) note("the baselines are fitted leave-one-game-out: they need two games (File > Analyse folder)");
}

// Mean S against the goal rate per bin, both on the bins' log scale (a rate of 0 on the
// bottom edge, hollow), the diagonal where S would be calibrated; a dot's size grows with n.
void reliability_diagram(const std::vector<model::ReliabilityBin>& bins) {
  ImGui::TextUnformatted("Reliability: goal rate (up) against mean S (right)");
  const float side = std::min(ImGui::GetContentRegionAvail().x, 220.0f);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(side, side));
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  const float pad = 4.0f, inner = side - 2 * pad;
  const auto at = [&](double s, double rate) {
    return ImVec2(o.x + pad + log_share(s) * inner, o.y + pad + (1.0f - log_share(rate)) * inner);
  };
  draw.AddRectFilled(o, ImVec2(o.x + side, o.y + side), IM_COL32(36, 36, 42, 255), 2.0f);
  for (int d = -4; d <= -1; ++d) {
    const double v = std::pow(10.0, d);
    draw.AddLine(at(v, 1e-6), at(v, 1.0), IM_COL32(255, 255, 255, 20));
    draw.AddLine(at(1e-6, v), at(1.0, v), IM_COL32(255, 255, 255, 20));
  }
  draw.AddLine(at(1e-5, 1e-5), at(1.0, 1.0), IM_COL32(200, 200, 210, 140), 1.0f);
  draw.AddText(at(1e-5, 1.0), IM_COL32(200, 200, 210, 160), "1");
  draw.AddText(ImVec2(o.x + pad, o.y + side - 16), IM_COL32(200, 200, 210, 160), "1e-5");
  draw.AddText(ImVec2(o.x + side - 34, o.y + side - 16), IM_COL32(200, 200, 210, 160), "S 1");
  ImVec2 previous;
  bool has_previous = false;
  for (const model::ReliabilityBin& b : bins) {
    if (b.n == 0) continue;
    const ImVec2 p = at(b.mean_s, b.goal_rate);
    if (has_previous) draw.AddLine(previous, p, IM_COL32(255, 170, 40, 120), 1.0f);
    const float radius = std::clamp(1.5f + std::sqrt(static_cast<float>(b.n)) * 0.6f, 2.0f, 7.0f);
    if (b.goal_rate > 0) draw.AddCircleFilled(p, radius, kGoal);
    else draw.AddCircle(p, radius, kGoal, 0, 1.5f);
    previous = p;
    has_previous = true;
  }
}

// Goals and non-goals per S bin (the reliability bins), each class as shares of its own count.
void s_distribution(const view::AnalysisResult& r) {
  const std::vector<model::ReliabilityBin>& bins = r.summary.reliability;
  if (bins.empty()) return;
  std::vector<std::array<int, 2>> counts(bins.size(), {0, 0});  // non-goals, goals
  std::array<int, 2> totals{0, 0};
  for (const analysis::ShotRow& row : r.rows) {
    std::size_t b = 0;
    while (b + 1 < bins.size() && row.s >= bins[b + 1].lo) ++b;
    ++counts[b][row.goal ? 1 : 0];
    ++totals[row.goal ? 1 : 0];
  }
  ImGui::TextUnformatted("S of goals and of non-goals (share of each, per bin)");
  ImGui::TextColored(ImColor(kGoal).Value, "goals %d", totals[1]);
  ImGui::SameLine();
  ImGui::TextColored(ImColor(kNoGoal).Value, "non-goals %d", totals[0]);
  const float width = std::min(ImGui::GetContentRegionAvail().x, 220.0f), height = 70.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.AddRectFilled(o, ImVec2(o.x + width, o.y + height), IM_COL32(36, 36, 42, 255), 2.0f);
  const float slot = width / static_cast<float>(bins.size());
  for (std::size_t b = 0; b < bins.size(); ++b) {
    for (int k = 0; k < 2; ++k) {
      if (totals[k] == 0 || counts[b][k] == 0) continue;
      const float share = static_cast<float>(counts[b][k]) / static_cast<float>(totals[k]);
      const float x0 = o.x + slot * static_cast<float>(b) + 1.0f + (k ? slot / 2 : 0.0f);
      draw.AddRectFilled(ImVec2(x0, o.y + height - share * (height - 4)), ImVec2(x0 + slot / 2 - 1.0f, o.y + height),
                         k ? kGoal : kNoGoal);
    }
  }
  draw.AddText(ImVec2(o.x + 2, o.y + 1), IM_COL32(200, 200, 210, 160), "S 1e-5");
  draw.AddText(ImVec2(o.x + width - 24, o.y + 1), IM_COL32(200, 200, 210, 160), "1");
}

// The log's file name without its folder and .rcg[.gz], so the row keeps room for the rest.
std::string short_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  for (const std::string_view ext : {".rcg.gz", ".rcg"})
    if (name.size() > ext.size() && name.ends_with(ext)) {
      name.resize(name.size() - ext.size());
      break;
    }
  return text::terminal_safe(name);
}

void shot_cells(const analysis::ShotRow& s, bool folder) {
  if (folder) {
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(short_name(s.file).c_str());
  }
  ImGui::TableNextColumn();
  ImGui::Text("%c", s.side);
  ImGui::TableNextColumn();
  ImGui::Text("%d", s.unum);
  ImGui::TableNextColumn();
  ImGui::Text("%.1f", s.d);
  ImGui::TableNextColumn();
  ImGui::Text("%.4f", s.s);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(s.xg ? figure(*s.xg).c_str() : "-");
  ImGui::TableNextColumn();
  if (s.goal) ImGui::TextColored(ImColor(kGoal).Value, "%s", s.outcome.c_str());
  else ImGui::TextUnformatted(s.outcome.c_str());
}

// One row per shot; a click asks for the jump to it (the host opens its log if need be).
void shot_list(const view::ViewState& view, const view::AnalysisResult& r, view::UiRequests& requests) {
  const bool folder = r.folder;
  const int columns = folder ? 8 : 7;
  // A folder's rows are wider (the log's name): they scroll sideways in a narrow panel.
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingFixedFit | (folder ? ImGuiTableFlags_ScrollX : 0);
  const float rows_height = ImGui::GetTextLineHeightWithSpacing() * 10.5f;
  if (!ImGui::BeginTable("##shots", columns, flags, ImVec2(0, rows_height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("cycle");
  if (folder) ImGui::TableSetupColumn("log");
  for (const char* name : {"side", "unum", "d", "S", "xG", "outcome"}) ImGui::TableSetupColumn(name);
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(r.rows.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const analysis::ShotRow& s = r.rows[static_cast<std::size_t>(i)];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::PushID(i);
      char label[16];
      std::snprintf(label, sizeof label, "%d", s.cycle);
      const bool here = !folder && view.current == s.show;
      if (ImGui::Selectable(label, here, ImGuiSelectableFlags_SpanAllColumns))
        requests.show_shot = view::ShotJump{s.file, s.show, s.cycle, {s.side == 'r' ? model::Side::Right : model::Side::Left, s.unum}, true};
      if (g_layout.rows == 0 || i < g_layout.first_row) {
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        g_layout.x = min.x, g_layout.y = min.y, g_layout.width = max.x - min.x, g_layout.row_height = max.y - min.y;
        g_layout.first_row = i, g_layout.rows = r.rows.size();
      }
      ImGui::PopID();
      shot_cells(s, folder);
    }
  }
  ImGui::EndTable();
}

}  // namespace

const AnalysisPanelLayout& analysis_panel_layout() { return g_layout; }

void analysis_section(view::ViewState& view, const view::FrameStatus& status, view::UiRequests& requests) {
  g_layout = {};
  if (!status.analysis) {
    ImGui::TextDisabled("no analysis here");
    return;
  }
  const view::ShotAnalysis& a = *status.analysis;
  const auto folder = a.folder();
  const view::AnalysisProgress folder_progress = a.folder_progress();
  const bool has_folder = folder || folder_progress.running;
  if (has_folder) {
    if (ImGui::RadioButton("open log", !view.analysis_shows_folder)) view.analysis_shows_folder = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("folder", view.analysis_shows_folder)) view.analysis_shows_folder = true;
  }
  const bool show_folder = has_folder && view.analysis_shows_folder;
  const auto result = show_folder ? folder : a.open_log();
  if (show_folder) ImGui::TextDisabled("%s", text::terminal_safe(folder ? folder->source : "").c_str());
  progress_and_failures(result.get(), show_folder ? folder_progress : a.open_log_progress());
  if (!result) {
    if (!show_folder && !a.open_log_progress().running)
      ImGui::TextDisabled("shots are found once a log has loaded\nFile > Analyse folder: many logs");
    return;
  }
  if (result->rows.empty()) {
    ImGui::TextDisabled("no shots");
    return;
  }
  shot_list(view, *result, requests);
  summary(view, *result);
  reliability_diagram(result->summary.reliability);
  s_distribution(*result);
}

}  // namespace fieldlens::ui
