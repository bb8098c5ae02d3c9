// The field's right-click menu: add a player at the cursor, remove the one under it.
#include <cstdio>
#include <vector>

#include "imgui.h"

#include "app/ui/panels.h"

namespace fieldlens::ui {
namespace {

std::vector<MenuItemSpot> g_items;  // the last frame's (field_menu_items)

const char* side_word(model::Side side) { return side == model::Side::Left ? "left" : "right"; }

std::optional<int> lowest_free_unum(const model::WorldState& world, model::Side side) {
  for (int unum = 1; unum <= model::kMaxPlayersPerSide; ++unum)
    if (!world.player(side, unum).on_pitch()) return unum;
  return std::nullopt;
}

}  // namespace

bool field_menu_item(const char* label, const char* shortcut, bool enabled) {
  const bool chosen = ImGui::MenuItem(label, shortcut, false, enabled);
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  g_items.push_back({label, (a.x + b.x) / 2, (a.y + b.y) / 2, enabled});
  return chosen;
}

const std::vector<MenuItemSpot>& field_menu_items() { return g_items; }

void field_menu(view::ViewState& view, const model::WorldState& world, const FieldMenuTarget& target,
                view::UiRequests* requests) {
  g_items.clear();
  if (!ImGui::BeginPopup(kFieldMenuId)) return;
  char label[64];
  for (const model::Side side : {model::Side::Left, model::Side::Right}) {
    if (const auto unum = lowest_free_unum(world, side)) {
      std::snprintf(label, sizeof label, "Add %s %d here", side_word(side), *unum);
      if (field_menu_item(label)) {
        const model::PlayerRef ref{side, *unum};
        if (view.what_if.add(view::new_player(ref, target.at))) view.selected = ref;
      }
    } else {
      std::snprintf(label, sizeof label, "Add %s player (all 11 on the pitch)", side_word(side));
      field_menu_item(label, nullptr, false);
    }
  }
  if (target.player) {
    std::snprintf(label, sizeof label, "Remove %c%d", target.player->side == model::Side::Left ? 'l' : 'r',
                  target.player->unum);
    if (field_menu_item(label, "Delete") && view.what_if.remove(*target.player) && view.selected == target.player)
      view.selected.reset();
  }
  if (requests) referee_menu_items(target, view.selected, *requests);
  ImGui::Separator();
  ImGui::TextDisabled("at (%.1f, %.1f)", target.at.x(), target.at.y());
  ImGui::EndPopup();
}

}  // namespace fieldlens::ui
