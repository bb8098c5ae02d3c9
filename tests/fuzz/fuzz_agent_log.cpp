// Fuzz target: a librcsc debug log (TEAM-UNUM.log) indexed, every cycle decoded, searched.
// With clang it is a libFuzzer target; with g++ it links fuzz_driver_main.cpp, seeded at run
// time with windows of the real game5_debug logs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "agentlog/agent_frame.h"
#include "agentlog/debug_log.h"
#include "agentlog/log_search.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const agentlog::DebugLog log = agentlog::DebugLog::from_bytes("fuzz.log", agentlog::SourceBytes::from_text(text));
  std::uint64_t lines = 0;
  for (const agentlog::CycleEntry& entry : log.entries()) {
    agentlog::CycleData cycle = log.decode(entry);
    for (agentlog::Shape& shape : cycle.shapes) agentlog::to_server_frame(shape, model::Side::Right);
    lines += cycle.messages.size() + cycle.shapes.size();
  }
  if (lines > log.counts().lines) __builtin_trap();  // decoded more lines than the file holds
  (void)agentlog::search_log(log, "pass");
  return 0;
}
