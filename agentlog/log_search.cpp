#include "agentlog/log_search.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>

namespace agentlog {

std::vector<int> search_log(const DebugLog& log, std::string_view needle, LevelMask levels) {
  std::vector<int> cycles;
  const std::string_view text = log.bytes();
  if (needle.empty() || needle.find('\n') != std::string_view::npos) return cycles;
  const auto& entries = log.entries();
  // 8 MB windows: their pages mapped in one call, dropped from resident memory once passed.
  constexpr std::size_t kWindow = std::size_t{8} << 20;
  std::size_t pos = 0;
  for (std::size_t window = 0; window < text.size() && pos < text.size(); window += kWindow) {
    const std::size_t window_end = std::min(text.size(), window + kWindow);
    if (pos >= window_end) continue;
    log.source().prefetch(window, kWindow + needle.size());
    // A match may start in this window and end in the next.
    const std::size_t scan_end = std::min(text.size(), window_end + needle.size() - 1);
    while (pos < window_end) {
      const void* hit = ::memmem(text.data() + pos, scan_end - pos, needle.data(), needle.size());
      if (hit == nullptr) {
        pos = window_end;
        break;
      }
      const auto at = static_cast<std::size_t>(static_cast<const char*>(hit) - text.data());
      pos = at + 1;
      const std::size_t index = log.entry_at(at);
      if (index >= entries.size()) continue;
      const CycleEntry& entry = entries[index];
      const auto line_start = text.rfind('\n', at);
      const std::size_t begin = line_start == std::string_view::npos ? 0 : line_start + 1;
      const auto line_end = text.find('\n', at);
      LineHeader header;
      // A header-less line inside an entry is text joined to the message before it.
      const bool has_header = parse_line_header(
          text.substr(begin, (line_end == std::string_view::npos ? text.size() : line_end) - begin), header);
      const bool in_message =
          !has_header || (text[begin + header.type_at] == 'M' && at > begin + header.type_at + 1);
      if (!in_message || (has_header && (header.level & levels) == 0)) continue;
      if (cycles.empty() || cycles.back() != entry.time.cycle) cycles.push_back(entry.time.cycle);
      // Nothing more to find in this cycle: go on after its last stopped step.
      std::size_t skip = index;
      while (skip + 1 < entries.size() && entries[skip + 1].time.cycle == entry.time.cycle) ++skip;
      pos = std::max<std::size_t>(pos, static_cast<std::size_t>(entries[skip].end));
    }
    if (window >= kWindow) log.source().release(window - kWindow, kWindow);
  }
  log.source().release(0, text.size());
  return cycles;
}

std::vector<SearchHit> search_logs(const std::vector<const DebugLog*>& logs, std::string_view needle,
                                   LevelMask levels, unsigned threads) {
  std::vector<std::vector<int>> per_log(logs.size());
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(1, logs.size())));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < logs.size();) per_log[i] = search_log(*logs[i], needle, levels);
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
  }
  std::vector<SearchHit> hits;
  for (std::size_t i = 0; i < logs.size(); ++i)
    for (int cycle : per_log[i]) hits.push_back({i, cycle});
  return hits;
}

}  // namespace agentlog
