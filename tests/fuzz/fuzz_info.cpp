// Fuzz target: the whole `fieldlens info` path, bytes -> load -> summarize -> JSON dump and
// text, as the command does it (info_json / print_info_text are what run_info calls). The
// JSON must parse back, carry the load's fault, and the text must hold no raw control byte.
// With clang: libFuzzer; with g++: fuzz_driver_main.cpp (seeds: prefixes of real logs).
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "app/cli/info_command.h"
#include "monitor/log_summary.h"
#include "monitor/rcg_reader.h"
#include "text/safe_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const monitor::LoadResult loaded = monitor::load_rcg_bytes(bytes, {}, 1);
  const monitor::LogSummary summary = monitor::summarize(*loaded.timeline);
  const nlohmann::json back =
      nlohmann::json::parse(text::json_dump(fieldlens::cli::info_json(summary, loaded), 2), nullptr, false);
  if (back.is_discarded()) __builtin_trap();
  if (loaded.error && back["error"]["byte_offset"] != loaded.error->byte_offset) __builtin_trap();
  std::ostringstream out;
  fieldlens::cli::print_info_text(out, summary, loaded, "fuzz.rcg");
  for (const char ch : out.str()) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n') || c == 0x7F) __builtin_trap();
  }
  return 0;
}
