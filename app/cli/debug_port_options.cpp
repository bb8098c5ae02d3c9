#include "app/cli/debug_port_options.h"

#include <CLI/CLI.hpp>

#include "monitor/udp_socket.h"

namespace fieldlens::cli {

void add_debug_port_options(CLI::App& root, GuiOptions& options) {
  root.add_option("--debug-port", options.debug_port,
                  "Live (--connect, Server > Connect): UDP port for the agents' debug-server messages (librcsc "
                  "--debug_server_connect); 0 turns it off")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  root.add_option("--debug-host", options.debug_host,
                  "Live: the address the debug port listens on (0.0.0.0: every interface, "
                  "for agents on other hosts)")
      ->capture_default_str();
}

std::optional<std::string> finish_debug_port_options(GuiOptions& options) {
  if (options.debug_host.find(':') != std::string::npos)
    return "--debug-host: '" + options.debug_host + "' is HOST:PORT; give the host only and the port with --debug-port";
  const monitor::EndpointParse host = monitor::parse_endpoint(options.debug_host, 1);
  if (!host.endpoint) return "--debug-host: " + host.error;
  options.debug_ip = host.endpoint->ip;
  return std::nullopt;
}

}  // namespace fieldlens::cli
