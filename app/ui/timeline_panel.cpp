// The bottom strip: transport buttons, speed, and the scrubber with goals and play-mode
// changes marked.
#include <cmath>
#include <cstdio>

#include "imgui.h"

#include "app/render/field_layers.h"
#include "app/ui/panels.h"
#include "app/view/playback.h"

namespace fieldlens::ui {

ScrubberRect timeline_panel(view::ViewState& view, const view::ShowSource& source,
                     const std::vector<view::TimelineMark>& marks, const render::FrameStatus& status) {
  const ImGuiIO& io = ImGui::GetIO();
  const std::size_t size = source.size();
  ScrubberRect rect;
  ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - kTimelineHeight));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, kTimelineHeight));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##timeline", nullptr, flags)) {
    if (ImGui::Button(view.playing ? "Pause" : "Play ", ImVec2(52, 0)) && size > 1) {
      if (!view.playing && view.current + 1 >= size) view.current = 0;
      view.playing = !view.playing;
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("##back", ImGuiDir_Left)) view::step(view, -1, size);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) view::step(view, 1, size);
    ImGui::SameLine();
    ImGui::Text("%gx", view.speed());
    ImGui::SameLine();
    const int cycle = size ? source.cycle(view.current) : 0;
    ImGui::Text("show %zu/%zu  cycle %d", size ? view.current + 1 : 0, size, cycle);
    if (status.live) {
      ImGui::SameLine();
      const bool at_live = view.follow_live;
      if (ImGui::Button(at_live ? "LIVE" : "go live (Ctrl+L)")) {
        view.follow_live = true;
        if (size) view.current = size - 1;
      }
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", status.source_label.c_str());

    // Scrubber.
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = 16.0f;
    ImGui::InvisibleButton("##scrubber", ImVec2(width, height));
    rect = ScrubberRect{origin.x, origin.y, width, height};
    ImDrawList& draw = *ImGui::GetWindowDrawList();
    draw.AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(50, 50, 56, 255), 3.0f);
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
    if (ImGui::IsItemActive() && size) {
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
  }
  ImGui::End();
  return rect;
}

}  // namespace fieldlens::ui
