// The panel docked right of the pitch. ImGui 1.86 (Debian) has no docking branch: one fixed
// window holds the sections, and a thin window over its left edge is the splitter.
#include <algorithm>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {
namespace {

struct SectionContext {
  view::ViewState& view;
  const model::WorldState& world;
  const model::FieldGeometry& field;
  const model::PlayerTypes& types;
  const view::FrameStatus& status;
  view::UiRequests& requests;
  const view::ShowSource& source;
};

// One row per section, in the order they are drawn; `shown` is the View menu's flag for it.
struct Section {
  const char* title;
  bool view::ViewState::*shown;
  void (*draw)(SectionContext& context);
  bool (*available)(const SectionContext& context) = nullptr;  // null: always
};

constexpr Section kSections[] = {
    {"Inspector", &view::ViewState::show_inspector,
     [](SectionContext& c) { inspector_section(c.view, c.world, c.field, c.types); }},
    {"Model parameters", &view::ViewState::show_model_panel, [](SectionContext& c) { model_params_section(c.view); }},
    {"Analysis", &view::ViewState::show_analysis_panel,
     [](SectionContext& c) { analysis_section(c.view, c.status, c.requests); }},
    {"Agent", &view::ViewState::show_agent_panel,
     [](SectionContext& c) { agent_section(c.view, c.source, c.status, c.world); },
     [](const SectionContext& c) { return agent_section_available(c.status); }},
};

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

// Dragging the panel's left edge: left widens it. The width is clamped where it is used.
void splitter(view::ViewState& view, const PanelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x - kSplitterWidth / 2, rect.y));
  ImGui::SetNextWindowSize(ImVec2(kSplitterWidth, rect.height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  // Without NoBringToFrontOnFocus (ImGui puts windows that have it behind all others): above the panel.
  const ImGuiWindowFlags flags = (kFixed & ~ImGuiWindowFlags_NoBringToFrontOnFocus) | ImGuiWindowFlags_NoBackground |
                                 ImGuiWindowFlags_NoScrollbar;
  if (ImGui::Begin("##side_splitter", nullptr, flags)) {
    ImGui::InvisibleButton("##drag", ImVec2(kSplitterWidth, rect.height));
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (ImGui::IsItemActive() && ImGui::GetIO().MouseDelta.x != 0) {
      const float widest = std::max(kSidePanelMinWidth, ImGui::GetIO().DisplaySize.x * kSidePanelMaxShare);
      view.side_panel_width = std::clamp(static_cast<float>(view.side_panel_width) - ImGui::GetIO().MouseDelta.x,
                                         kSidePanelMinWidth, widest);
    }
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

}  // namespace

float side_panel_width(const view::ViewState& view, float display_width) {
  if (!view.show_ui || !view.show_side_panel) return 0.0f;
  const float widest = std::max(kSidePanelMinWidth, display_width * kSidePanelMaxShare);
  return std::min(std::clamp(static_cast<float>(view.side_panel_width), kSidePanelMinWidth, widest), display_width);
}

void side_panel(view::ViewState& view, const PanelRect& rect, const model::WorldState& world,
                const model::FieldGeometry& field, const model::PlayerTypes& types, const view::FrameStatus& status,
                view::UiRequests& requests, const view::ShowSource& source) {
  if (rect.width <= 0 || rect.height <= 0) return;
  ImGui::SetNextWindowPos(ImVec2(rect.x, rect.y));
  ImGui::SetNextWindowSize(ImVec2(rect.width, rect.height));
  ImGui::SetNextWindowBgAlpha(1.0f);  // docked: nothing of the field shows through
  // The scrollbar always there: one that appears only once the content overflows comes a frame
  // late, after the window may have stopped drawing (redraw only what changed).
  if (ImGui::Begin("##side_panel", nullptr, kFixed | ImGuiWindowFlags_AlwaysVerticalScrollbar)) {
    SectionContext context{view, world, field, types, status, requests, source};
    bool any = false;
    for (const Section& s : kSections) {
      if (!(view.*s.shown) || (s.available && !s.available(context))) continue;
      any = true;
      ImGui::SetNextItemOpen(true, ImGuiCond_Appearing);
      if (ImGui::CollapsingHeader(s.title, &(view.*s.shown))) s.draw(context);
    }
    if (!any) ImGui::TextDisabled("View menu: Inspector, Model parameters, Analysis\nF9 hides this panel");
  }
  ImGui::End();
  splitter(view, rect);
}

}  // namespace fieldlens::ui
