#pragma once
// Where the window reads the agents' debug-server messages from: their .dcl files, or a debug
// port that agents send to live (--debug_server_connect). One interface, so the Agent panel
// and the belief layer do not care which.
#include <optional>

#include "agentlog/debug_message.h"
#include "model/side.h"

namespace agentlog {

class DebugViewSource {
 public:
  virtual ~DebugViewSource() = default;
  // The agent's message of `cycle` (its last stopped step), already in the server's frame
  // (agent_frame.h); nothing when that agent sent none for that cycle. Safe to call from the
  // UI thread while a live source is being filled.
  virtual std::optional<DebugView> view(model::Side side, int unum, int cycle) const = 0;
};

}  // namespace agentlog
