// The bottom strip: transport buttons, speed, the scrubber with goals and play-mode
// changes marked, and the decision strip under it (possession, the holder's decision and
// its S over the game).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imgui.h"

#include "app/render/field_layers.h"
#include "app/ui/panels.h"
#include "app/view/decision_strip.h"
#include "app/view/menu_hints.h"
#include "app/view/playback.h"
#include "app/view/shot_marks.h"
#include "text/safe_text.h"

namespace fieldlens::ui {
namespace {

ImU32 side_colour(model::Side side) {  // the teams' colours on the pitch
  return side == model::Side::Left ? IM_COL32(255, 215, 0, 255) : IM_COL32(225, 45, 45, 255);
}

ImU32 action_colour(model::OffensiveAction action) {
  switch (action) {
    case model::OffensiveAction::Shoot: return IM_COL32(255, 80, 80, 255);
    case model::OffensiveAction::Pass: return IM_COL32(90, 170, 255, 255);
    case model::OffensiveAction::Dribble: return IM_COL32(90, 220, 120, 255);
    case model::OffensiveAction::Hold: return IM_COL32(150, 150, 160, 255);
  }
  return IM_COL32(150, 150, 160, 255);
}

// The Analysis panel's shots of the open log along the strip's bottom edge: a goal as an
// orange dot, any other shot as a blue triangle. Returns the hover text of the shot within 3
// pixels of `mouse_x`, if any.
std::string shot_marks(const view::FrameStatus& status, const view::ShowSource& source, float x0, float width,
                       float bottom, float mouse_x) {
  if (!status.analysis) return {};
  const auto result = status.analysis->open_log();
  if (!result) return {};
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  std::string hovered;
  for (const view::ShotMark& m : view::shot_marks(*result, source)) {
    const float x = static_cast<float>(view::scrub_x(m.show, x0, width, source.size()));
    if (m.goal) draw.AddCircleFilled(ImVec2(x, bottom - 4.0f), 3.5f, IM_COL32(255, 170, 40, 255));
    else draw.AddTriangleFilled(ImVec2(x, bottom - 7.0f), ImVec2(x - 3.0f, bottom - 1.0f), ImVec2(x + 3.0f, bottom - 1.0f),
                                IM_COL32(120, 170, 230, 255));
    if (std::abs(x - mouse_x) < 3.0f) hovered = view::shot_mark_text(result->rows[m.row]);
  }
  return hovered;
}

// Rows from the top: possession, decision, then the plot of S (log scale) with the shoot
// threshold dotted, played shots (the ball heading into a goal) as white ticks, the model's
// shoot decisions as red triangles and goals as lines across it; the analysed shots at the
// bottom (shot_marks).
StripRect decision_strip(view::ViewState& view, const view::ShowSource& source, const view::DecisionSeries& series,
                         const std::vector<view::TimelineMark>& marks, float width, const view::FrameStatus& status) {
  const ImGuiIO& io = ImGui::GetIO();
  const std::size_t size = source.size();
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const float height = kDecisionStripHeight - ImGui::GetStyle().ItemSpacing.y;
  ImGui::InvisibleButton("##decision_strip", ImVec2(width, height));
  const StripRect rect{o.x, o.y, width, height};
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  const float band = 5.0f, plot_top = o.y + 2 * band + 3.0f, plot_bottom = o.y + height;
  draw.AddRectFilled(ImVec2(o.x, o.y), ImVec2(o.x + width, o.y + height), IM_COL32(36, 36, 42, 255), 2.0f);
  const int columns = std::max(1, static_cast<int>(width));
  const std::vector<view::StripColumn> cols = view::strip_columns(series, size, columns);
  // S spans decades (0.0004 midfield, 0.6 to shoot): a log scale from 1e-5 to 1, faint decades.
  const auto s_y = [&](double s) {
    const double t = (std::log10(std::max(s, 1e-5)) + 5.0) / 5.0;
    return plot_bottom - static_cast<float>(std::clamp(t, 0.0, 1.0)) * (plot_bottom - plot_top - 1.0f);
  };
  for (const double decade : {1e-4, 1e-3, 1e-2, 1e-1})
    draw.AddLine(ImVec2(o.x, s_y(decade)), ImVec2(o.x + width, s_y(decade)), IM_COL32(255, 255, 255, 18));
  const float threshold_y = s_y(series.config().params.shoot_threshold);
  for (float x = o.x; x < o.x + width; x += 6.0f)
    draw.AddLine(ImVec2(x, threshold_y), ImVec2(x + 2.0f, threshold_y), IM_COL32(255, 80, 80, 110));
  ImVec2 previous;
  bool has_previous = false;
  for (int c = 0; c < columns; ++c) {
    const view::StripColumn& col = cols[static_cast<std::size_t>(c)];
    const float x = o.x + static_cast<float>(c);
    if (col.possession) draw.AddRectFilled(ImVec2(x, o.y), ImVec2(x + 1.0f, o.y + band), side_colour(*col.possession));
    if (col.action)
      draw.AddRectFilled(ImVec2(x, o.y + band + 1.0f), ImVec2(x + 1.0f, o.y + 2 * band + 1.0f), action_colour(*col.action));
    if (col.recorded_shot)  // a played shot: a white tick through the plot's top
      draw.AddLine(ImVec2(x + 0.5f, plot_top - 1.0f), ImVec2(x + 0.5f, plot_top + 7.0f), IM_COL32(250, 250, 250, 255), 1.5f);
    if (col.shot) draw.AddTriangleFilled(ImVec2(x - 3.0f, plot_top - 1.0f), ImVec2(x + 3.0f, plot_top - 1.0f),
                                         ImVec2(x + 0.5f, plot_top + 5.0f), IM_COL32(255, 80, 80, 255));
    if (std::isnan(col.max_s)) {
      has_previous = false;
      continue;
    }
    const ImVec2 point(x + 0.5f, s_y(col.max_s));
    if (has_previous) draw.AddLine(previous, point, IM_COL32(230, 230, 240, 220), 1.0f);
    else draw.AddRectFilled(ImVec2(point.x - 0.5f, point.y - 0.5f), ImVec2(point.x + 0.5f, point.y + 0.5f), IM_COL32(230, 230, 240, 220));
    previous = point;
    has_previous = true;
  }
  for (const view::TimelineMark& m : marks) {
    if (m.kind != view::TimelineMark::Kind::Goal) continue;
    const float x = static_cast<float>(view::scrub_x(m.show_index, o.x, width, size));
    draw.AddLine(ImVec2(x, plot_top), ImVec2(x, plot_bottom), IM_COL32(255, 90, 60, 255), 2.0f);
  }
  const std::string shot = shot_marks(status, source, o.x, width, plot_bottom, io.MousePos.x);
  if (size) {
    const float x = static_cast<float>(view::scrub_x(view.current, o.x, width, size));
    draw.AddLine(ImVec2(x, o.y), ImVec2(x, plot_bottom), IM_COL32(230, 230, 240, 160), 1.0f);
  }
  if (ImGui::IsItemHovered() && size) {
    const std::size_t i = view::scrub_index(io.MousePos.x, o.x, width, size);
    ImGui::SetTooltip("%s%s%s", view::strip_hover_text(series, source, i).c_str(), shot.empty() ? "" : "\n",
                      text::terminal_safe(shot).c_str());
  }
  if (ImGui::IsItemActive() && size) {
    view.playing = false;
    view::seek(view, view::scrub_index(io.MousePos.x, o.x, width, size), size);
  }
  return rect;
}

}  // namespace

ScrubberRect timeline_panel(view::ViewState& view, const view::ShowSource& source,
                     const std::vector<view::TimelineMark>& marks, const view::FrameStatus& status) {
  const ImGuiIO& io = ImGui::GetIO();
  const std::size_t size = source.size();
  ScrubberRect rect;
  const bool strip = view.show_decision_strip && status.decisions;
  const float panel_height = kTimelineHeight + (strip ? kDecisionStripHeight : 0.0f);
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - panel_height));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, panel_height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##timeline", nullptr, flags)) {
    if (ImGui::Button(view.playing ? "Pause" : "Play ", ImVec2(52, 0)) && size > 1) {
      if (!view.playing && view.current + 1 >= size) view.current = 0;
      view.playing = !view.playing;
      view.reverse = false;
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("##back", ImGuiDir_Left)) view::step(view, -1, size);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) view::step(view, 1, size);
    ImGui::SameLine();
    ImGui::Text("%s%gx", view.reverse ? "-" : "", view.speed());
    ImGui::SameLine();
    const int cycle = size ? source.cycle(view.current) : 0;
    ImGui::Text("show %zu/%zu  cycle %d", size ? view.current + 1 : 0, size, cycle);
    if (status.live) {
      ImGui::SameLine();
      const bool at_live = view.follow_live;
      const std::string go_live = "go live (" + view::menu_key_hint(view::MenuCommand::BackToLive) + ")";
      if (ImGui::Button(at_live ? "LIVE" : view.live_frozen ? "frozen (Space: live)" : go_live.c_str())) {
        view.follow_live = true;
        view.live_frozen = false;
        if (size) view.current = size - 1;
      }
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", text::terminal_safe(status.source_label).c_str());  // a path: any bytes

    // Scrubber.
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = 16.0f;
    ImGui::InvisibleButton("##scrubber", ImVec2(width, height));
    rect = ScrubberRect{origin.x, origin.y, width, height, {}};
    ImDrawList& draw = *ImGui::GetWindowDrawList();
    draw.AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(50, 50, 56, 255), 3.0f);
    if (const auto loop = view::clamped_loop(view.loop, size)) {  // the loop's range, under the marks
      const float x0 = static_cast<float>(view::scrub_x(loop->first, origin.x, width, size));
      const float x1 = static_cast<float>(view::scrub_x(loop->last, origin.x, width, size));
      draw.AddRectFilled(ImVec2(x0, origin.y), ImVec2(std::max(x1, x0 + 2.0f), origin.y + height), IM_COL32(240, 200, 60, 110));
    }
    for (const view::TimelineMark& m : marks) {
      const float x = static_cast<float>(view::scrub_x(m.show_index, origin.x, width, size));
      if (m.kind == view::TimelineMark::Kind::Goal)
        draw.AddRectFilled(ImVec2(x - 1.5f, origin.y - 2), ImVec2(x + 1.5f, origin.y + height + 2), IM_COL32(255, 90, 60, 255));
      else
        draw.AddLine(ImVec2(x, origin.y + height * 0.55f), ImVec2(x, origin.y + height), IM_COL32(150, 150, 170, 255));
    }
    if (size) {
      const float x = static_cast<float>(view::scrub_x(view.current, origin.x, width, size));
      draw.AddRectFilled(ImVec2(origin.x, origin.y + height - 3), ImVec2(x, origin.y + height), IM_COL32(90, 160, 255, 255));
      draw.AddCircleFilled(ImVec2(x, origin.y + height / 2), 6.0f, IM_COL32(230, 230, 240, 255));
    }
    if (io.KeyShift && ImGui::IsItemClicked() && size) {  // Shift+click: the loop's nearer end
      view.loop = view::loop_with_nearer_end(view.loop, view.current, view::scrub_index(io.MousePos.x, origin.x, width, size));
    } else if (ImGui::IsItemActive() && size && !io.KeyShift) {
      view.playing = false;
      view::seek(view, view::scrub_index(io.MousePos.x, origin.x, width, size), size);
    }
    if (ImGui::IsItemHovered() && size) {
      const std::size_t i = view::scrub_index(io.MousePos.x, origin.x, width, size);
      const std::string* label = nullptr;
      for (const view::TimelineMark& m : marks)
        if (std::abs(view::scrub_x(m.show_index, origin.x, width, size) - io.MousePos.x) < 3) label = &m.label;
      ImGui::SetTooltip("cycle %d%s%s", source.cycle(i), label ? "  " : "", label ? label->c_str() : "");
    }
    if (strip) rect.strip = decision_strip(view, source, *status.decisions, marks, width, status);
  }
  ImGui::End();
  return rect;
}

}  // namespace fieldlens::ui
