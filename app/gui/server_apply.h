#pragma once
// Server > Apply what-if: the view's edits sent to the live server through the session
// (view::server_commands), and the server's replies as one line for the UI.
#include <string>

#include "app/gui/game_session.h"
#include "model/what_if.h"

namespace fieldlens::gui {

// Sends each command; returns what to show: "sent 2 commands: (dispplayer ..) ...; skipped: ..."
// or why nothing was sent (not connected, no edits).
std::string apply_to_server(GameSession& session, const model::WhatIfLayer& layer, const model::WorldState& edited);

// The replies that came since the last call, as "server: (ok move)"; empty when none.
std::string take_reply_line(GameSession& session);

}  // namespace fieldlens::gui
