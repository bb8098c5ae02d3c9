#pragma once
// The live session's debug port (--debug-port, --debug-host): the agents' debug-server messages
// (--debug_server_connect) received beside the monitor connection into a store the Agent panel
// and the belief layer read (agentlog::DebugViewSource).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agentlog/debug_receiver.h"
#include "agentlog/live_debug_store.h"

namespace fieldlens::gui {

struct DebugPort {
  std::shared_ptr<agentlog::LiveDebugStore> store;    // null when the port could not open
  std::unique_ptr<agentlog::DebugReceiver> receiver;  // null once closed (the store stays)
};

// Who may send: this machine (127.0.0.1), the rcssserver host (its agents usually run beside
// it) and, when bound to one address of this machine's, that address.
std::vector<std::uint32_t> allowed_debug_senders(const monitor::UdpEndpoint& bind, std::uint32_t server_ip);

// Opens the port; on failure nothing is open and `error` names the port and the option.
DebugPort open_debug_port(const monitor::UdpEndpoint& bind, std::uint32_t server_ip, std::string& error);

// "debug port 127.0.0.1:6032: 22 agents, 9891 messages (0 rejected, 0 foreign)"; "" when none.
std::string debug_port_status(const DebugPort& port);

}  // namespace fieldlens::gui
