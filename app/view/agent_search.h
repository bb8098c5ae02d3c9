#pragma once
// The Agent panel's find box: the next or previous cycle whose messages hold a text, in the
// selected player's log or in every player's, and the show the timeline jumps to for it.
#include <cstddef>
#include <optional>
#include <string_view>

#include "app/view/agent_mind.h"
#include "app/view/show_source.h"

namespace fieldlens::view {

enum class AgentSearchScope { ThisPlayer, EveryPlayer };

struct AgentMatch {
  model::PlayerRef player;
  int cycle = 0;
  bool operator==(const AgentMatch&) const = default;
};

// From (`from`'s player, `from`'s cycle): the first match after it (`forward`) or the last
// before it, ordered by cycle, then by player (left 1..11, right 1..11); none past the end.
std::optional<AgentMatch> find_agent_match(const AgentMind& mind, std::string_view needle, agentlog::LevelMask levels,
                                           AgentSearchScope scope, const AgentMatch& from, bool forward);

// The first show of `cycle` in `source` (whose cycles never go back), or none.
std::optional<std::size_t> show_of_cycle(const ShowSource& source, int cycle);

}  // namespace fieldlens::view
