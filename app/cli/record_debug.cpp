#include "app/cli/record_debug.h"

#include <CLI/CLI.hpp>

#include <cstdio>

#include "text/safe_text.h"

namespace fieldlens::cli {

void add_debug_out_options(CLI::App& record, DebugOutOptions& options) {
  record.add_option("--debug-out", options.path,
                    "Also save the agents' debug-server datagrams (--debug_server_connect) to FILE, as "
                    "[uint32 LE length][bytes] records; gzip when it ends in .gz");
  record.add_option("--debug-port", options.port, "With --debug-out: the UDP port the agents send to")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  record.add_option("--debug-host", options.host, "With --debug-out: the address that port listens on")
      ->capture_default_str();
}

std::unique_ptr<DebugRecording> DebugRecording::start(const DebugOutOptions& options, std::uint32_t server_ip,
                                                      std::string& error) {
  const monitor::EndpointParse host = monitor::parse_endpoint(options.host, 1);
  if (!host.endpoint || options.host.find(':') != std::string::npos) {
    error = "--debug-host: " + (host.endpoint ? "give the host only; the port is --debug-port" : host.error);
    return nullptr;
  }
  std::unique_ptr<DebugRecording> r(new DebugRecording);
  r->path_ = options.path;
  if (!r->file_.open(options.path)) {
    error = "--debug-out: " + r->file_.error();
    return nullptr;
  }
  agentlog::DebugReceiverOptions listen;
  listen.bind = {host.endpoint->ip, static_cast<std::uint16_t>(options.port)};
  listen.allowed = {monitor::kLoopbackIp};
  for (const std::uint32_t ip : {server_ip, host.endpoint->ip})
    if (ip != 0 && ip != monitor::kLoopbackIp) listen.allowed.push_back(ip);
  // The store counts what came (agents, rejected); it keeps little: the file is the record.
  auto store = std::make_shared<agentlog::LiveDebugStore>(agentlog::LiveDebugBound{64, 16});
  agentlog::DebugCaptureFile* file = &r->file_;
  r->receiver_ = std::make_unique<agentlog::DebugReceiver>(listen, store,
                                                           [file](std::string_view d) { file->write(d); });
  if (!r->receiver_->start(error)) return nullptr;
  return r;
}

bool DebugRecording::finish() {
  receiver_->stop();
  const agentlog::LiveDebugCounts c = receiver_->store()->counts();
  const std::uint64_t saved = file_.records();
  const bool ok = file_.close();
  const std::string path = text::terminal_safe(path_);
  if (!ok) {
    std::fprintf(stderr, "fieldlens record: writing '%s' failed: %s\n", path.c_str(),
                 text::terminal_safe(file_.error()).c_str());
    return false;
  }
  std::fprintf(stderr, "debug: saved %llu datagrams from %zu agents to %s (%llu unreadable, %llu from other hosts ignored)\n",
               static_cast<unsigned long long>(saved), receiver_->store()->agents(), path.c_str(),
               static_cast<unsigned long long>(c.rejected + c.unattributed),
               static_cast<unsigned long long>(c.foreign));
  return true;
}

}  // namespace fieldlens::cli
