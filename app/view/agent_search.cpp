#include "app/view/agent_search.h"

#include <vector>

#include "agentlog/log_search.h"

namespace fieldlens::view {
namespace {

// Ordering key of a match: cycle, then the player's place in the mind's (sorted) list.
struct Key {
  int cycle = 0;
  std::size_t player = 0;
  auto operator<=>(const Key&) const = default;
};

}  // namespace

std::optional<AgentMatch> find_agent_match(const AgentMind& mind, std::string_view needle, agentlog::LevelMask levels,
                                           AgentSearchScope scope, const AgentMatch& from, bool forward) {
  if (needle.empty()) return std::nullopt;
  std::vector<const agentlog::DebugLog*> logs;
  std::vector<std::size_t> place;  // index into mind.players() of each log searched
  std::size_t from_place = 0;
  for (std::size_t i = 0; i < mind.players().size(); ++i) {
    const AgentPlayer& p = mind.players()[i];
    if (p.player == from.player) from_place = i;
    if (!p.log || (scope == AgentSearchScope::ThisPlayer && !(p.player == from.player))) continue;
    logs.push_back(p.log.get());
    place.push_back(i);
  }
  if (logs.empty()) return std::nullopt;
  const Key start{from.cycle, from_place};
  std::optional<Key> best;
  for (const agentlog::SearchHit& hit : agentlog::search_logs(logs, needle, levels)) {
    const Key k{hit.cycle, place[hit.log]};
    if (forward ? (k > start && (!best || k < *best)) : (k < start && (!best || k > *best))) best = k;
  }
  if (!best) return std::nullopt;
  return AgentMatch{mind.players()[best->player].player, best->cycle};
}

std::optional<std::size_t> show_of_cycle(const ShowSource& source, int cycle) {
  std::size_t lo = 0, hi = source.size();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (source.cycle(mid) < cycle) lo = mid + 1;
    else hi = mid;
  }
  if (lo < source.size() && source.cycle(lo) == cycle) return lo;
  return std::nullopt;
}

}  // namespace fieldlens::view
