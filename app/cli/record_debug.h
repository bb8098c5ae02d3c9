#pragma once
// `fieldlens record --debug-out FILE`: beside the game log, the agents' debug-server datagrams
// (librcsc --debug_server_connect) received on --debug-host:--debug-port, saved as they came in
// the fixtures' capture form ([uint32 LE length][bytes], gzip for .gz), to replay or read later.
#include <cstdint>
#include <memory>
#include <string>

#include "agentlog/debug_capture_file.h"
#include "agentlog/debug_receiver.h"

namespace CLI {
class App;
}

namespace fieldlens::cli {

struct DebugOutOptions {
  std::string path;  // empty: not recorded
  std::string host = "127.0.0.1";
  int port = agentlog::kDebugServerPort;
};
void add_debug_out_options(CLI::App& record, DebugOutOptions& options);

class DebugRecording {
 public:
  // Listening and writing; nullptr and `error` (naming the option) when it cannot.
  static std::unique_ptr<DebugRecording> start(const DebugOutOptions& options, std::uint32_t server_ip,
                                               std::string& error);
  // Stops listening (what was queued is still saved), closes the file and says what it holds
  // on stderr; false on a write error.
  bool finish();

 private:
  DebugRecording() = default;
  std::string path_;
  agentlog::DebugCaptureFile file_;
  std::unique_ptr<agentlog::DebugReceiver> receiver_;
};

}  // namespace fieldlens::cli
