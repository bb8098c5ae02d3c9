#pragma once
// The debug-server messages agents send live (--debug_server_connect), kept for the window: a
// network thread adds datagrams, the UI reads views (DebugViewSource) at the same time. Keyed
// by (side, unum, cycle) from each message's self token and (time C,S); the last message of a
// cycle wins (its last stopped step). Memory is bounded: per agent the newest `cycles` cycles,
// of which all but the newest 1-2 chunks are kept zlib-compressed, `chunk_cycles` together.
// The text is kept as sent and parsed only when a view is asked for.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "agentlog/debug_view_source.h"

namespace agentlog {

struct LiveDebugBound {
  // Per agent: a whole game with extra time (2 x 3000 + 2 x 1000 cycles, ~60 MB for 22 agents at
  // ~334 B a cycle); an hour, like the live timeline, would hold ~265 MB.
  std::size_t cycles = 9000;
  std::size_t chunk_cycles = 64;  // compressed together (~5x smaller on real messages)
};

struct LiveDebugCounts {
  std::uint64_t accepted = 0;        // stored (a later message of the same cycle replaces it)
  std::uint64_t rejected = 0;        // unparsable: no (time), not format-version 5, broken
  std::uint64_t unattributed = 0;    // parsed, but without a self token: whose is unknown
  std::uint64_t foreign = 0;         // from a sender that is not allowed (add_foreign)
  std::uint64_t skipped_tokens = 0;  // unknown or malformed tokens inside accepted messages
  std::uint64_t late = 0;            // for a cycle already compressed (reordered, or a damaged time)
  std::uint64_t restarts = 0;        // an agent went back to cycle 0 (a new game): its history began again
  std::uint64_t cycles_dropped = 0;  // older than the bound
  std::string first_rejection;       // why the first rejected datagram was rejected
  std::uint64_t total() const { return accepted + rejected + unattributed + foreign + late; }
};

class LiveDebugStore final : public DebugViewSource {
 public:
  // An agent back at cycle 0 from past this is in a new game; below it, still before kick-off.
  static constexpr int kNewGameAfter = 16;
  explicit LiveDebugStore(LiveDebugBound bound = {});
  ~LiveDebugStore() override;
  LiveDebugStore(const LiveDebugStore&) = delete;
  LiveDebugStore& operator=(const LiveDebugStore&) = delete;

  // One datagram as received (its trailing NUL allowed). Nothing when stored, else why not.
  std::optional<std::string> add(std::string_view datagram);
  void add_foreign();  // a datagram from a sender that is not allowed, dropped unread

  std::optional<DebugView> view(model::Side side, int unum, int cycle) const override;
  // The stored message text of that cycle (without the NUL), as the agent sent it.
  std::optional<std::string> text(model::Side side, int unum, int cycle) const;
  // The newest cycle stored for the agent, if any.
  std::optional<int> newest_cycle(model::Side side, int unum) const;

  LiveDebugCounts counts() const;
  std::size_t agents() const;          // agents heard from (both sides, coaches as unum 0)
  std::size_t memory_bytes() const;    // the kept text, compressed and not
  std::size_t cycles_kept() const;     // over all agents

 private:
  struct Agent;
  static constexpr int kUnums = 12;  // 0 the coach, 1..11
  Agent* agent(model::Side side, int unum) const;
  bool store(Agent& a, int cycle, std::string_view text);  // false: late, dropped

  LiveDebugBound bound_;
  mutable std::mutex mutex_;
  std::array<std::unique_ptr<Agent>, 2 * kUnums> agents_;
  LiveDebugCounts counts_;
};

}  // namespace agentlog
