#pragma once
// Compares what a live debug store holds with the players' own .dcl files of the game5_debug
// fixture: for each player and cycle, the store's text must be the .dcl's last record of that
// cycle byte for byte, and the view (in the server's frame) the .dcl record turned the same way.
#include <string>
#include <vector>

#include "agentlog/live_debug_store.h"

namespace agentlog_test {

struct DclComparison {
  std::size_t compared = 0;    // (player, cycle) pairs with a .dcl record
  std::size_t mismatches = 0;  // text or view differs, or the store has none
  std::string first;           // the first mismatch, described
};

// `only`: the players to compare ("HeliosR-10" ...); empty: all 22.
DclComparison compare_with_dcl(const agentlog::LiveDebugStore& store, const std::vector<int>& cycles,
                               const std::vector<std::string>& only = {});

}  // namespace agentlog_test
