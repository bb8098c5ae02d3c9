#include "agentlog/dcl_file.h"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace agentlog {

DclFile DclFile::open(const std::string& path) {
  std::string error;
  SourceBytes bytes = SourceBytes::open(path, error);
  DclFile file = from_bytes(path, std::move(bytes));
  if (!error.empty()) file.issues_.add({path, 0, file.bytes_.view().size(), error});
  return file;
}

DclFile DclFile::from_bytes(std::string name, SourceBytes bytes) {
  DclFile file;
  file.name_ = std::move(name);
  file.bytes_ = std::move(bytes);
  file.index();
  return file;
}

namespace {

// "(time C,S)" near the start of a message.
std::optional<LogTime> message_time(std::string_view message) {
  const auto at = message.substr(0, 256).find("(time ");
  if (at == std::string_view::npos) return std::nullopt;
  const char* p = message.data() + at + 6;
  const char* end = message.data() + message.size();
  LogTime t;
  auto [q, ec] = std::from_chars(p, end, t.cycle);
  if (ec != std::errc() || q >= end || *q != ',' || t.cycle < 0) return std::nullopt;
  auto [r, ec2] = std::from_chars(q + 1, end, t.stopped);
  if (ec2 != std::errc() || r >= end || *r != ')' || t.stopped < 0) return std::nullopt;
  return t;
}

}  // namespace

void DclFile::index() {
  const std::string_view text = bytes_.view();
  std::size_t pos = 0;
  std::uint64_t line_no = 0;
  std::optional<LogTime> last;
  constexpr std::string_view kDebug = "%% debug [";
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool cut = end == std::string_view::npos;
    if (cut) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_no;
    ++counts_.lines;
    if (cut) issues_.add({name_, line_no, pos, "last line has no newline (file cut or still being written)"});
    if (line.starts_with(kDebug)) {
      ++counts_.debug_lines;
      // Brackets are not a safe delimiter ("[Pass:11]" in a say): the message ends at the last ']'.
      // A cut record (a live file, a damaged one) has no ']' at its end: never take a ']' of a
      // say label inside it for the end.
      std::string_view trimmed = line;
      while (!trimmed.empty() && trimmed.back() == ' ') trimmed.remove_suffix(1);
      const auto close = !trimmed.empty() && trimmed.back() == ']' ? trimmed.size() - 1 : std::string_view::npos;
      const auto message = close != std::string_view::npos && close >= kDebug.size()
                               ? line.substr(kDebug.size(), close - kDebug.size())
                               : std::string_view{};
      const auto time = close != std::string_view::npos ? message_time(message) : std::nullopt;
      if (close == std::string_view::npos || close < kDebug.size()) {
        issues_.add({name_, line_no, pos, "debug record without its closing ']': skipped"});
      } else if (!time) {
        issues_.add({name_, line_no, pos, "debug record without a valid (time C,S): skipped"});
      } else if (last && !(*time > *last)) {
        ++counts_.repeated;
        issues_.add({name_, line_no, pos, "debug record time " + std::to_string(time->cycle) + "," +
                                              std::to_string(time->stopped) + " not after the previous: not indexed"});
      } else {
        last = time;
        records_.push_back({*time, pos + kDebug.size(), static_cast<std::uint32_t>(message.size()), line_no});
      }
    } else if (line.starts_with("%% step ")) {
      ++counts_.step_lines;
    } else {
      ++counts_.other_lines;
      issues_.add({name_, line_no, pos, "line is neither '%% step N' nor '%% debug [...]': skipped"});
    }
    pos = cut ? end : end + 1;
  }
}

std::span<const DclRecord> DclFile::cycle_records(int cycle) const {
  const auto lo = std::lower_bound(records_.begin(), records_.end(), cycle,
                                   [](const DclRecord& r, int c) { return r.time.cycle < c; });
  auto hi = lo;
  while (hi != records_.end() && hi->time.cycle == cycle) ++hi;
  return {lo, hi};
}

std::string_view DclFile::text(const DclRecord& record) const {
  return bytes_.view().substr(static_cast<std::size_t>(record.offset), record.length);
}

DebugView DclFile::decode(const DclRecord& record) const { return parse_debug_message(text(record)); }

}  // namespace agentlog
