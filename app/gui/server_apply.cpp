#include "app/gui/server_apply.h"

#include "app/view/what_if_apply.h"

namespace fieldlens::gui {

std::string apply_to_server(GameSession& session, const model::WhatIfLayer& layer, const model::WorldState& edited) {
  if (!session.live()) return "apply: not connected to a server";
  if (layer.empty()) return "apply: no what-if edits";
  const view::ServerApply apply =
      view::server_commands(layer, edited, view::coach_mode(session.timeline().params().server));
  std::string line = "sent " + std::to_string(apply.commands.size()) + " command" +
                     (apply.commands.size() == 1 ? "" : "s");
  std::size_t failed = 0;
  for (const std::string& c : apply.commands) {
    if (!session.send(c)) ++failed;
    line += " " + c;
  }
  if (failed) line += "; " + std::to_string(failed) + " could not be queued";
  for (const std::string& s : apply.skipped) line += "; skipped " + s;
  return line;
}

std::string take_reply_line(GameSession& session) {
  std::string line;
  for (const monitor::ServerReply& r : session.take_replies()) line += (line.empty() ? "server: " : " ") + r.text;
  return line;
}

}  // namespace fieldlens::gui
