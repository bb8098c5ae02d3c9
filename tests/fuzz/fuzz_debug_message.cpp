// Fuzz target: a debug-server message (one datagram) parsed and turned to the server's frame,
// and the same bytes read as a .dcl file, every record decoded. libFuzzer with clang; with g++
// fuzz_driver_main.cpp, seeded with windows of the real game5_debug .dcl files.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  agentlog::DebugView view = agentlog::parse_debug_message(text);
  agentlog::to_server_frame(view, model::Side::Right);
  const agentlog::DclFile dcl = agentlog::DclFile::from_bytes("fuzz.dcl", agentlog::SourceBytes::from_text(text));
  for (const agentlog::DclRecord& record : dcl.records()) {
    agentlog::DebugView v = dcl.decode(record);
    agentlog::to_server_frame(v, model::Side::Right);
  }
  return 0;
}
