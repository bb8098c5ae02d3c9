// Fuzz target: a debug-server message (one datagram) parsed and turned to the server's frame,
// the same bytes read as a .dcl file, every record decoded, and the first records' messages and
// the bytes cut at each NUL fed as datagrams to a live debug store, then read back. libFuzzer
// with clang; with g++ fuzz_driver_main.cpp, seeded with windows of the real game5_debug .dcl files.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "agentlog/agent_frame.h"
#include "agentlog/dcl_file.h"
#include "agentlog/live_debug_store.h"

namespace {

// Into a live store kept across inputs (small bound: sealing and eviction run). What it takes
// must read back under its own key, byte for byte: the newest chunks are never evicted.
// `parsed`: the datagram already parsed (any frame: side, number and time do not turn).
void feed_live_store(std::string_view datagram, const agentlog::DebugView& parsed) {
  static agentlog::LiveDebugStore store(agentlog::LiveDebugBound{40, 4});
  if (store.add(datagram)) return;  // not stored, and why
  const auto stored = store.text(*agentlog::side_of(parsed), parsed.self->unum, parsed.time.cycle);
  while (!datagram.empty() && datagram.back() == '\0') datagram.remove_suffix(1);
  if (!stored || *stored != datagram) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  agentlog::DebugView view = agentlog::parse_debug_message(text);
  agentlog::to_server_frame(view, model::Side::Right);
  const agentlog::DclFile dcl = agentlog::DclFile::from_bytes("fuzz.dcl", agentlog::SourceBytes::from_text(text));
  std::size_t fed = 0;
  for (const agentlog::DclRecord& record : dcl.records()) {
    agentlog::DebugView v = dcl.decode(record);
    agentlog::to_server_frame(v, model::Side::Right);
    if (fed++ < 2) feed_live_store(dcl.text(record), v);  // the first records' messages, as datagrams
  }
  // The bytes as datagrams, cut at each NUL (a datagram ends with one).
  if (text.find('\0') == std::string_view::npos) {
    feed_live_store(text, view);
    return 0;
  }
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t nul = std::min(text.find('\0', at), text.size());
    const std::string_view datagram = text.substr(at, nul - at + (nul < text.size()));
    feed_live_store(datagram, agentlog::parse_debug_message(datagram));
    at = nul + 1;
  }
  return 0;
}
