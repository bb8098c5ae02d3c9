// Fuzz target: the binary monitor decoders (v1 dispinfo_t, v2 dispinfo_t2) and the binary
// game-log reader (v1, v2, v3) over arbitrary bytes. With clang it links libFuzzer; with g++ it
// links fuzz_driver_main.cpp, seeded at run time with records of the real v1/v2 captures.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "monitor/binary_log_reader.h"
#include "monitor/binary_monitor.h"
#include "monitor/message_decoder.h"
#include "monitor/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const int version : {1, 2}) {
    monitor::Timeline timeline;
    const monitor::DecodeOutcome outcome = monitor::apply_binary_datagram(bytes, version, timeline);
    if (outcome.kind == monitor::DecodeOutcome::Error && timeline.size() != 0) __builtin_trap();
    if (outcome.kind == monitor::DecodeOutcome::Show) {
      // What the timeline holds reads back as the struct decodes.
      model::WorldState direct;
      const std::string_view body = bytes.substr(version == 1 ? 2 : 4);
      const auto e = version == 1 ? monitor::decode_showinfo_v1(body, direct) : monitor::decode_showinfo_v2(body, direct);
      if (e || timeline.size() != 1 || !(timeline.world(0) == direct)) __builtin_trap();
    }
  }
  {  // by size, as the live client's sink sees it
    monitor::Timeline timeline;
    (void)monitor::apply_datagram(bytes, timeline);
  }
  // As the records of a v3 / v2 log, or a v1 log (no header), fed in two pieces.
  for (const std::string_view header : {monitor::kBinaryLogV3Magic, monitor::kBinaryLogV2Magic, std::string_view()}) {
    if (header.empty() && !monitor::binary_log_version(bytes)) continue;
    monitor::Timeline timeline;
    monitor::BinaryLogReader reader(timeline);
    const bool ok = reader.feed(header) && reader.feed(bytes.substr(0, size / 2)) &&
                    reader.feed(bytes.substr(size / 2)) && reader.finish();
    if (!ok && !reader.error()) __builtin_trap();
    if (reader.offset() > size + header.size()) __builtin_trap();
  }
  return 0;
}
