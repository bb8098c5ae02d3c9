#include "app/gui/referee_reply.h"

namespace fieldlens::gui {

std::string RefereeWatch::send(GameSession& session, const std::string& command) {
  if (!session.live()) return "referee: not connected to a server";
  const monitor::Timeline& timeline = session.timeline();
  const int cycle = timeline.empty() ? 0 : timeline.key(timeline.size() - 1).cycle;
  watch_ = Watch{timeline.message_count(), cycle};
  if (!session.send(command)) {
    watch_.reset();
    return "referee: " + command + " could not be queued";
  }
  return "sent " + command;
}

std::string RefereeWatch::take_line(const GameSession& session) {
  if (!watch_) return "";
  const monitor::Timeline& timeline = session.timeline();
  std::string line;
  for (const monitor::ServerMessage& m : timeline.messages_from(watch_->next_message)) {
    if (m.cycle < watch_->cycle || m.cycle > watch_->cycle + 1 || m.text.rfind("(referee ", 0) != 0) continue;
    line += (line.empty() ? "server: " : " ") + m.text;
  }
  watch_->next_message = timeline.message_count();
  if (!timeline.empty() && timeline.key(timeline.size() - 1).cycle > watch_->cycle + 1) watch_.reset();
  return line;
}

}  // namespace fieldlens::gui
