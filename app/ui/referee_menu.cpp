// The pitch menu's referee section, live only: drop ball or a free kick at the click, a card
// for the selected player (else the one under the click). Each asks the host to send it.
#include <cstdio>

#include "imgui.h"

#include "app/ui/panels.h"
#include "app/view/referee_commands.h"

namespace fieldlens::ui {

void referee_menu_items(const FieldMenuTarget& target, const std::optional<model::PlayerRef>& selected,
                        view::UiRequests& requests) {
  using view::RefereeCall;
  ImGui::Separator();
  const auto ask = [&](const char* label, RefereeCall call, const std::optional<model::PlayerRef>& player) {
    const auto command = view::referee_command(call, target.at, player);
    if (field_menu_item(label, nullptr, command.has_value())) requests.referee_command = command;
  };
  ask("Drop ball here", RefereeCall::DropBall, std::nullopt);
  ask("Free kick left here", RefereeCall::FreeKickLeft, std::nullopt);
  ask("Free kick right here", RefereeCall::FreeKickRight, std::nullopt);
  const std::optional<model::PlayerRef> player = selected ? selected : target.player;
  char label[64];
  const char side = player && player->side == model::Side::Right ? 'r' : 'l';
  std::snprintf(label, sizeof label, player ? "Yellow card to %c%d" : "Yellow card (select a player)", side,
                player ? player->unum : 0);
  ask(label, RefereeCall::YellowCard, player);
  std::snprintf(label, sizeof label, player ? "Red card to %c%d" : "Red card (select a player)", side,
                player ? player->unum : 0);
  ask(label, RefereeCall::RedCard, player);
}

}  // namespace fieldlens::ui
