#pragma once
// Text search across debug logs: the (log, cycle) pairs whose `M` messages hold a text, every
// log scanned on its own thread. Case-sensitive byte search (memmem): logs need not be UTF-8.
#include <cstddef>
#include <string_view>
#include <vector>

#include "agentlog/debug_log.h"

namespace agentlog {

struct SearchHit {
  std::size_t log = 0;  // index into the logs searched
  int cycle = 0;
};

// Hits in log order, then cycle order, one per (log, cycle). Only messages whose level &
// `levels` != 0 count.
std::vector<SearchHit> search_logs(const std::vector<const DebugLog*>& logs, std::string_view needle,
                                   LevelMask levels = kAllLevels, unsigned threads = 0);

// The same for one log (the panel's next / previous match uses it).
std::vector<int> search_log(const DebugLog& log, std::string_view needle, LevelMask levels = kAllLevels);

}  // namespace agentlog
