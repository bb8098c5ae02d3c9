// The side panel's Agent section: what the selected agent wrote at the shown cycle (its debug
// log's messages, each with its level), librcsc's level check boxes, a find box that jumps to
// the next / previous cycle whose messages match (this player's log or every player's), and
// the belief-error strip (belief against truth over the game, its median, p90, worst cycles).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "imgui.h"

#include "app/ui/panels.h"
#include "app/view/agent_mind.h"
#include "app/view/agent_search.h"
#include "app/view/belief_errors.h"
#include "text/safe_text.h"

namespace fieldlens::ui {
namespace {

constexpr float kMessagesHeight = 180.0f;
constexpr float kBeliefStripHeight = 40.0f;
constexpr int kNamedLevelBits[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 31};

void jump_to(view::ViewState& view, const view::ShowSource& source, int cycle) {
  if (const auto show = view::show_of_cycle(source, cycle)) {
    view.current = *show;
    view.playing = false;
    view.follow_live = false;
  }
}

void level_boxes(view::ViewState& view) {
  if (!ImGui::TreeNode("Levels")) return;
  if (ImGui::SmallButton("all")) view.agent_levels = agentlog::kAllLevels;
  ImGui::SameLine();
  if (ImGui::SmallButton("none")) view.agent_levels = 0;
  int column = 0;
  for (const int bit : kNamedLevelBits) {
    bool on = (view.agent_levels >> bit) & 1u;
    if (column++ % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + ImGui::GetCursorStartPos().x);
    if (ImGui::Checkbox(agentlog::level_bit_name(bit).c_str(), &on))
      view.agent_levels = on ? view.agent_levels | (1u << bit) : view.agent_levels & ~(1u << bit);
  }
  ImGui::TreePop();
}

void find_box(view::ViewState& view, const view::ShowSource& source, const view::AgentMind& mind, int cycle) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%s", view.agent_search.c_str());
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - 110.0f));
  const bool enter = ImGui::InputText("##agent_find", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  view.agent_search = buffer;
  ImGui::SameLine();
  const bool previous = ImGui::SmallButton("<##agent_find");
  ImGui::SameLine();
  const bool next = ImGui::SmallButton(">##agent_find") || enter;
  ImGui::SameLine();
  ImGui::Checkbox("all##agent_find", &view.agent_search_every);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("search every player's log (off: the selected player's)");
  if (!(previous || next) || view.agent_search.empty()) return;
  const view::AgentMatch from{view.selected.value_or(model::PlayerRef{model::Side::Left, 1}), cycle};
  const auto scope = view.agent_search_every ? view::AgentSearchScope::EveryPlayer : view::AgentSearchScope::ThisPlayer;
  const auto hit = view::find_agent_match(mind, view.agent_search, view.agent_levels, scope, from, next);
  if (!hit) {
    view.agent_search_note = std::string("no match ") + (next ? "after" : "before") + " cycle " + std::to_string(cycle);
    return;
  }
  view.agent_search_note.clear();
  view.auto_select = false;
  view.selected = hit->player;
  jump_to(view, source, hit->cycle);
}

void messages(const view::ViewState& view, const view::AgentMind& mind, int cycle) {
  const agentlog::CycleData data = mind.cycle(*view.selected, cycle, view.agent_levels);
  ImGui::Text("cycle %d: %zu messages, %zu shapes", cycle, data.messages.size(), data.shapes.size());
  ImGui::BeginChild("##agent_messages", ImVec2(0, kMessagesHeight), true, ImGuiWindowFlags_HorizontalScrollbar);
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(data.messages.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const agentlog::Message& m = data.messages[static_cast<std::size_t>(i)];
      ImGui::TextDisabled("%d %s", m.stopped, agentlog::level_names(m.level).c_str());
      ImGui::SameLine();
      ImGui::TextUnformatted(text::valid_utf8(m.text).c_str());
    }
  }
  ImGui::EndChild();
}

// The chosen object's error over the game, one column per pixel (its worst in the column),
// the shown cycle marked; hover names the cycle and error, a click jumps there.
void belief_strip(view::ViewState& view, const view::ShowSource& source, const view::BeliefErrorSeries& series,
                  int cycle) {
  const std::vector<view::BeliefErrorRow>& rows = series.rows();
  if (rows.empty()) {
    ImGui::TextDisabled(series.done() ? "no belief (.dcl) for this player" : "computing belief errors ...");
    return;
  }
  const std::string name = view::belief_object_name(view.belief_object);
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("error of", name.c_str())) {
    for (int o = 0; o < view::kBeliefObjects; ++o)
      if (ImGui::Selectable(view::belief_object_name(o).c_str(), o == view.belief_object)) view.belief_object = o;
    ImGui::EndCombo();
  }
  const view::BeliefSummary s = view::summarize(rows, view.belief_object);
  if (s.samples == 0) {
    ImGui::TextDisabled("never believed");
    return;
  }
  ImGui::Text("median %.2f m  p90 %.2f m  (%zu cycles)", s.median, s.p90, s.samples);
  ImGui::TextUnformatted("worst:");
  for (const view::BeliefErrorRow& r : s.worst_rows) {
    char label[48];
    std::snprintf(label, sizeof label, "%d (%.1f m)##worst%d", r.cycle,
                  r.error[static_cast<std::size_t>(view.belief_object)], r.cycle);
    ImGui::SameLine();
    if (ImGui::SmallButton(label)) jump_to(view, source, r.cycle);
  }
  const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##belief_strip", ImVec2(width, kBeliefStripHeight));
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  draw.AddRectFilled(o, ImVec2(o.x + width, o.y + kBeliefStripHeight), IM_COL32(36, 36, 42, 255), 2.0f);
  const int columns = static_cast<int>(width);
  const std::vector<float> cols = view::belief_strip_columns(rows, view.belief_object, columns);
  const double top = std::max(1.0, s.worst);
  for (int c = 0; c < columns; ++c) {
    const float e = cols[static_cast<std::size_t>(c)];
    if (std::isnan(e)) continue;
    const float h = static_cast<float>(std::min(1.0, e / top)) * (kBeliefStripHeight - 2.0f);
    const float x = o.x + static_cast<float>(c);
    draw.AddRectFilled(ImVec2(x, o.y + kBeliefStripHeight - 1.0f - h), ImVec2(x + 1.0f, o.y + kBeliefStripHeight - 1.0f),
                       e > s.p90 ? IM_COL32(255, 110, 80, 255) : IM_COL32(120, 190, 255, 255));
  }
  const int first = rows.front().cycle, last = rows.back().cycle;
  if (last > first && cycle >= first && cycle <= last) {
    const float x = o.x + static_cast<float>(cycle - first) / static_cast<float>(last - first) * (width - 1.0f);
    draw.AddLine(ImVec2(x, o.y), ImVec2(x, o.y + kBeliefStripHeight), IM_COL32(230, 230, 240, 160), 1.0f);
  }
  if (ImGui::IsItemHovered()) {
    const int column = static_cast<int>(ImGui::GetIO().MousePos.x - o.x);
    const view::BeliefErrorRow& r = view::row_at_column(rows, column, columns);
    const float e = r.error[static_cast<std::size_t>(view.belief_object)];
    if (std::isnan(e)) ImGui::SetTooltip("cycle %d: %s not believed", r.cycle, name.c_str());
    else ImGui::SetTooltip("cycle %d: %s %.2f m off", r.cycle, name.c_str(), e);
    if (ImGui::IsItemClicked()) jump_to(view, source, r.cycle);
  }
}

}  // namespace

bool agent_section_available(const view::FrameStatus& status) {
  return status.agent != nullptr || !status.agent_status.empty();
}

void agent_section(view::ViewState& view, const view::ShowSource& source, const view::FrameStatus& status,
                   const model::WorldState& world) {
  if (!status.agent_status.empty()) ImGui::TextWrapped("%s", text::valid_utf8(status.agent_status).c_str());
  if (!status.agent) return;
  const view::AgentMind& mind = *status.agent;
  const int cycle = world.cycle;
  ImGui::Checkbox("every player's drawings", &view.agent_every_player);
  level_boxes(view);
  find_box(view, source, mind, cycle);
  if (!view.agent_search_note.empty()) ImGui::TextDisabled("%s", view.agent_search_note.c_str());
  if (!view.selected) {
    ImGui::TextDisabled("select a player (click, 1..9, 0, -)");
    return;
  }
  // A live debug port gives beliefs without any log file: the player may have no entry.
  const view::AgentPlayer* player = mind.player(*view.selected);
  ImGui::Text("%c %d  %s", model::side_char(view.selected->side), view.selected->unum,
              player ? text::valid_utf8(text::shortened(player->team, 40)).c_str() : "");
  if (player && player->log) messages(view, mind, cycle);
  else ImGui::TextDisabled("no debug log (.log) for this player");
  const view::BeliefErrorSeries* errors = status.belief_errors;
  if (errors && errors->mind() == &mind && errors->player() == *view.selected) belief_strip(view, source, *errors, cycle);
}

}  // namespace fieldlens::ui
