#include "app/gui/debug_port.h"

#include <algorithm>

namespace fieldlens::gui {

std::vector<std::uint32_t> allowed_debug_senders(const monitor::UdpEndpoint& bind, std::uint32_t server_ip) {
  std::vector<std::uint32_t> allowed{monitor::kLoopbackIp};
  for (const std::uint32_t ip : {server_ip, bind.ip})
    if (ip != 0 && std::find(allowed.begin(), allowed.end(), ip) == allowed.end()) allowed.push_back(ip);
  return allowed;
}

DebugPort open_debug_port(const monitor::UdpEndpoint& bind, std::uint32_t server_ip, std::string& error) {
  DebugPort port;
  agentlog::DebugReceiverOptions options;
  options.bind = bind;
  options.allowed = allowed_debug_senders(bind, server_ip);
  auto store = std::make_shared<agentlog::LiveDebugStore>();
  auto receiver = std::make_unique<agentlog::DebugReceiver>(options, store);
  if (!receiver->start(error)) return port;
  port.store = std::move(store);
  port.receiver = std::move(receiver);
  return port;
}

std::string debug_port_status(const DebugPort& port) {
  if (!port.store) return "";
  const agentlog::LiveDebugCounts c = port.store->counts();
  const std::string where =
      port.receiver ? "debug port " + monitor::to_string(port.receiver->local_endpoint()) : "debug port (closed)";
  return where + ": " + std::to_string(port.store->agents()) + " agents, " + std::to_string(c.accepted) +
         " messages (" + std::to_string(c.rejected + c.unattributed + c.late) + " rejected, " +
         std::to_string(c.foreign) + " foreign)";
}

}  // namespace fieldlens::gui
