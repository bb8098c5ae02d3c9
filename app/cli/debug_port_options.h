#pragma once
// --debug-port / --debug-host: when live (--connect, or Server > Connect), where the window listens for the agents'
// debug-server messages (librcsc --debug_server_connect). Checked before any window opens;
// each error names its option.
#include <optional>
#include <string>

#include "app/cli/commands.h"

namespace fieldlens::cli {

void add_debug_port_options(CLI::App& root, GuiOptions& options);
// Resolves --debug-host into options.debug_ip; the error when the options cannot be used.
std::optional<std::string> finish_debug_port_options(GuiOptions& options);

}  // namespace fieldlens::cli
