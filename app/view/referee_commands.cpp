#include "app/view/referee_commands.h"

#include "monitor/monitor_commands.h"

namespace fieldlens::view {

std::optional<std::string> referee_command(RefereeCall call, const model::Vec2& at,
                                           const std::optional<model::PlayerRef>& player) {
  switch (call) {
    case RefereeCall::DropBall: return monitor::format_drop_ball(at.x(), at.y());
    case RefereeCall::FreeKickLeft: return monitor::format_free_kick(at.x(), at.y(), model::Side::Left);
    case RefereeCall::FreeKickRight: return monitor::format_free_kick(at.x(), at.y(), model::Side::Right);
    case RefereeCall::YellowCard:
    case RefereeCall::RedCard:
      if (!player) return std::nullopt;
      return monitor::format_card(player->side, player->unum,
                                  call == RefereeCall::YellowCard ? monitor::Card::Yellow : monitor::Card::Red);
  }
  return std::nullopt;
}

}  // namespace fieldlens::view
