#include "agentlog/debug_log.h"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace agentlog {

DebugLog DebugLog::open(const std::string& path) {
  std::string error;
  SourceBytes bytes = SourceBytes::open(path, error);
  DebugLog log = from_bytes(path, std::move(bytes));
  if (!error.empty()) log.issues_.add({path, 0, log.bytes_.view().size(), error});
  return log;
}

DebugLog DebugLog::from_bytes(std::string name, SourceBytes bytes) {
  DebugLog log;
  log.name_ = std::move(name);
  log.bytes_ = std::move(bytes);
  log.index();
  return log;
}

void DebugLog::index() {
  const std::string_view text = bytes_.view();
  const char* const base = text.data();
  const std::size_t size = text.size();
  constexpr std::size_t kReleaseEvery = std::size_t{8} << 20;  // resident: ~2 windows a thread
  std::size_t released = 0;
  std::size_t pos = 0;
  std::uint64_t line_no = 0;
  bool have_time = false, skipping = false;
  LogTime last{};
  std::size_t prefix_len = 0;  // "C,S " of the current entry, for the fast same-key test
  const char* prefix = nullptr;
  CycleEntry* current = nullptr;
  std::size_t prefetched = 0;

  while (pos < size) {
    if (pos >= prefetched) {
      bytes_.prefetch(prefetched, kReleaseEvery);
      prefetched += kReleaseEvery;
    }
    const char* nl = static_cast<const char*>(std::memchr(base + pos, '\n', size - pos));
    const std::size_t line_end = nl != nullptr ? static_cast<std::size_t>(nl - base) : size;
    const std::size_t next = nl != nullptr ? line_end + 1 : size;
    const std::string_view line(base + pos, line_end - pos);
    ++line_no;
    ++counts_.lines;
    if (nl == nullptr)
      issues_.add({name_, line_no, pos, "last line has no newline (file cut or still being written)"});

    // Same header as the current entry: only the level and type letter are read.
    if (current != nullptr && line.size() > prefix_len + 2 && std::memcmp(line.data(), prefix, prefix_len) == 0) {
      long long level = 0;
      const char* lv = line.data() + prefix_len;
      const auto [p, ec] = std::from_chars(lv, line.data() + line.size(), level);
      if (ec == std::errc() && p + 2 <= line.data() + line.size() && *p == ' ' &&
          (p + 2 == line.data() + line.size() || p[2] == ' ' || p[2] == '\r')) {
        current->levels |= static_cast<LevelMask>(static_cast<std::uint64_t>(level) & 0xffffffffu);
        ++counts_.by_type[static_cast<unsigned char>(p[1]) & 0x7f];
        ++counts_.indexed;
        ++current->lines;
        current->end = next;
        pos = next;
        continue;
      }
    }
    LineHeader header;
    if (!parse_line_header(line, header)) {
      if (current != nullptr) {
        ++counts_.stray;
        ++current->lines;
        current->end = next;
        issues_.add({name_, line_no, pos, "line without a 'CYCLE,STOPPED LEVEL TYPE' header: joined to the "
                                          "message before it"});
      } else {
        ++counts_.stray;
        issues_.add({name_, line_no, pos, skipping ? "text without a time header after an out-of-order time: skipped"
                                                   : "line without a 'CYCLE,STOPPED LEVEL TYPE' header: skipped"});
      }
    } else if (header.time == last && current != nullptr) {
      // Same time, other spelling ("5 ..." after "5,0 ..."): same entry.
      ++counts_.indexed;
      ++counts_.by_type[static_cast<unsigned char>(line[header.type_at]) & 0x7f];
      current->levels |= header.level;
      ++current->lines;
      current->end = next;
    } else if (!have_time || header.time.cycle > last.cycle ||
               (header.time.cycle == last.cycle && header.time != last && current != nullptr)) {
      // Within one cycle the stopped count may restart: before kick-off the agent counts
      // 0,0 ... 0,N, and the kick-off decision is 0,0 again (observed). A new entry, kept.
      have_time = true;
      skipping = false;
      last = header.time;
      entries_.push_back({header.time, pos, next, line_no, 1, header.level});
      current = &entries_.back();
      prefix = line.data();
      prefix_len = line.find(' ') + 1;
      ++counts_.indexed;
      ++counts_.by_type[static_cast<unsigned char>(line[header.type_at]) & 0x7f];
    } else {
      if (!skipping)
        issues_.add({name_, line_no, pos,
                     "time " + std::to_string(header.time.cycle) + "," + std::to_string(header.time.stopped) +
                         " goes back from " + std::to_string(last.cycle) + "," + std::to_string(last.stopped) +
                         " (restarted agent or joined files?): not indexed until the time passes it"});
      skipping = true;
      current = nullptr;
      ++counts_.out_of_order;
    }
    pos = next;
    if (pos - released >= kReleaseEvery) {
      bytes_.release(released, pos - released);
      released = pos / 4096 * 4096;
    }
  }
  bytes_.release(released, size - released);
}

std::span<const CycleEntry> DebugLog::cycle_entries(int cycle) const {
  const auto lo = std::lower_bound(entries_.begin(), entries_.end(), cycle,
                                   [](const CycleEntry& e, int c) { return e.time.cycle < c; });
  auto hi = lo;
  while (hi != entries_.end() && hi->time.cycle == cycle) ++hi;
  return {lo, hi};
}

const CycleEntry* DebugLog::entry_for(LogTime time) const {
  const auto entries = cycle_entries(time.cycle);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->time == time) return &*it;
  return nullptr;
}

std::size_t DebugLog::entry_at(std::uint64_t offset) const {
  const auto it = std::upper_bound(entries_.begin(), entries_.end(), offset,
                                   [](std::uint64_t off, const CycleEntry& e) { return off < e.offset; });
  if (it == entries_.begin()) return entries_.size();
  const auto index = static_cast<std::size_t>(it - entries_.begin()) - 1;
  return offset < entries_[index].end ? index : entries_.size();
}

void DebugLog::decode_into(const CycleEntry& entry, LevelMask levels, CycleData& out) const {
  const std::string_view text = bytes_.view();
  std::size_t pos = static_cast<std::size_t>(entry.offset);
  const std::size_t end = std::min<std::size_t>(static_cast<std::size_t>(entry.end), text.size());
  std::uint64_t line_no = entry.first_line;
  std::uint32_t decoded = 0;
  bool last_was_kept_message = false;
  for (; pos < end; ++line_no) {
    std::size_t line_end = text.find('\n', pos);
    if (line_end == std::string_view::npos || line_end > end) line_end = end;
    const std::string_view line = text.substr(pos, line_end - pos);
    const std::size_t at = pos;
    pos = line_end + 1;
    if (++decoded > kMaxDecodedLines) {
      out.issues.add({name_, line_no, at, "more than 65536 lines in one cycle: the rest not decoded"});
      break;
    }
    ParsedLine parsed = parse_log_line(line);
    switch (parsed.kind) {
      case LineKind::Message:
        last_was_kept_message = (parsed.message.level & levels) != 0;
        if (last_was_kept_message) out.messages.push_back(std::move(parsed.message));
        break;
      case LineKind::Shape:
        last_was_kept_message = false;
        if ((parsed.shape.level & levels) != 0) out.shapes.push_back(std::move(parsed.shape));
        break;
      case LineKind::Stray:
        ++out.stray_joined;
        if (last_was_kept_message) {
          out.messages.back().text += '\n';
          out.messages.back().text.append(line);
        }
        break;
      case LineKind::BadShape:
        last_was_kept_message = false;
        out.issues.add({name_, line_no, at, std::string("shape '") + line[parsed.header.type_at] +
                                                "' with missing or non-finite numbers: skipped"});
        break;
      case LineKind::UnknownType:
        last_was_kept_message = false;
        out.issues.add({name_, line_no, at, std::string("unknown line type '") + line[parsed.header.type_at] +
                                                "': skipped"});
        break;
    }
  }
}

CycleData DebugLog::decode(const CycleEntry& entry, LevelMask levels) const {
  CycleData out;
  decode_into(entry, levels, out);
  return out;
}

CycleData DebugLog::decode_cycle(int cycle, LevelMask levels) const {
  CycleData out;
  for (const CycleEntry& entry : cycle_entries(cycle)) decode_into(entry, levels, out);
  return out;
}

}  // namespace agentlog
