#include "agentlog/live_debug_store.h"

#include <algorithm>
#include <deque>
#include <map>

#include "agentlog/agent_frame.h"
#include "agentlog/cycle_text_chunk.h"

namespace agentlog {

struct LiveDebugStore::Agent {
  std::map<int, std::string> open;  // the newest cycles, as sent
  std::deque<std::shared_ptr<const CycleTextChunk>> sealed;  // older ones, oldest first
  std::size_t open_bytes = 0, sealed_bytes = 0, sealed_cycles = 0;
  int newest = -1;
  // The chunk a reader inflated last, kept for the next look-up (the UI asks cycle after cycle).
  std::shared_ptr<const CycleTextChunk> inflated_chunk;
  std::shared_ptr<const std::string> inflated;

  void clear() { *this = Agent{}; }
};

namespace {

// Why a parsed datagram cannot be stored at all; nothing when it can.
std::optional<std::string> rejection(const DebugView& v) {
  if (!v.has_time) return v.first_problem.empty() ? "no (time C,S)" : "no (time C,S); " + v.first_problem;
  if (v.format_version != 5) return "format-version is not 5";
  if (v.unbalanced_tokens > 0) return "damaged: " + v.first_problem;
  if (!v.closed) return "cut short: the message's list does not close";
  return std::nullopt;
}

std::string_view without_nul(std::string_view text) {
  while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
  return text;
}

}  // namespace

LiveDebugStore::LiveDebugStore(LiveDebugBound bound) : bound_(bound) {
  bound_.chunk_cycles = std::max<std::size_t>(bound_.chunk_cycles, 1);
  for (auto& a : agents_) a = std::make_unique<Agent>();
}

LiveDebugStore::~LiveDebugStore() = default;

LiveDebugStore::Agent* LiveDebugStore::agent(model::Side side, int unum) const {
  if (unum < 0 || unum >= kUnums) return nullptr;
  return agents_[static_cast<std::size_t>(model::side_index(side) * kUnums + unum)].get();
}

std::optional<std::string> LiveDebugStore::add(std::string_view datagram) {
  const std::string_view text = without_nul(datagram);
  const DebugView v = parse_debug_message(text);  // outside the lock: the UI keeps reading meanwhile
  const std::optional<std::string> why = rejection(v);
  const std::optional<model::Side> side = side_of(v);
  std::lock_guard lock(mutex_);
  if (why) {
    ++counts_.rejected;
    if (counts_.first_rejection.empty()) counts_.first_rejection = *why;
    return why;
  }
  Agent* a = side ? agent(*side, v.self->unum) : nullptr;
  if (a == nullptr) {
    ++counts_.unattributed;
    return v.self ? "self token names no side l / r and uniform number 0..11"
                  : "no self token: whose message it is is unknown";
  }
  if (!store(*a, v.time.cycle, text)) return "late: cycle " + std::to_string(v.time.cycle) + " is already compressed";
  ++counts_.accepted;
  counts_.skipped_tokens += v.skipped_tokens;
  return std::nullopt;
}

bool LiveDebugStore::store(Agent& a, int cycle, std::string_view text) {
  // Cycle 0 after the agent was well past it is a new game (agents restarted, server too):
  // its history begins again. Anything else at or before what is already sealed is late (or
  // its time is damaged): dropped, so one bad datagram can never wipe an agent's history.
  if (cycle == 0 && a.newest > kNewGameAfter) {
    counts_.cycles_dropped += a.open.size() + a.sealed_cycles;
    ++counts_.restarts;
    a.clear();
  } else if (!a.sealed.empty() && cycle <= a.sealed.back()->last_cycle()) {
    ++counts_.late;
    return false;
  }
  std::string& slot = a.open[cycle];
  a.open_bytes = a.open_bytes - slot.size() + text.size();
  slot.assign(text);
  a.newest = std::max(a.newest, cycle);
  if (a.open.size() >= 2 * bound_.chunk_cycles) {
    std::map<int, std::string> oldest;
    for (std::size_t i = 0; i < bound_.chunk_cycles; ++i) {
      auto node = a.open.extract(a.open.begin());
      a.open_bytes -= node.mapped().size();
      oldest.insert(std::move(node));
    }
    auto chunk = std::make_shared<const CycleTextChunk>(CycleTextChunk::seal(oldest));
    a.sealed_cycles += chunk->cycles();
    a.sealed_bytes += chunk->stored_bytes();
    a.sealed.push_back(std::move(chunk));
  }
  // At least the newest bound_.cycles stay: a chunk goes only when the rest still hold them.
  while (!a.sealed.empty() && a.sealed_cycles - a.sealed.front()->cycles() + a.open.size() >= bound_.cycles) {
    const CycleTextChunk& gone = *a.sealed.front();
    a.sealed_cycles -= gone.cycles();
    a.sealed_bytes -= gone.stored_bytes();
    counts_.cycles_dropped += gone.cycles();
    a.sealed.pop_front();
  }
  return true;
}

void LiveDebugStore::add_foreign() {
  std::lock_guard lock(mutex_);
  ++counts_.foreign;
}

std::optional<std::string> LiveDebugStore::text(model::Side side, int unum, int cycle) const {
  Agent* a = agent(side, unum);
  if (a == nullptr) return std::nullopt;
  std::shared_ptr<const CycleTextChunk> chunk;
  {
    std::lock_guard lock(mutex_);
    if (const auto it = a->open.find(cycle); it != a->open.end()) return it->second;
    const auto it = std::lower_bound(a->sealed.begin(), a->sealed.end(), cycle,
                                     [](const auto& c, int wanted) { return c->last_cycle() < wanted; });
    if (it == a->sealed.end() || !(*it)->holds(cycle)) return std::nullopt;
    chunk = *it;
    if (chunk == a->inflated_chunk) return chunk->text_in(*a->inflated, cycle);
  }
  // Inflating (~0.1 ms) happens outside the lock, so the network thread is not held up.
  std::optional<std::string> raw = chunk->inflate();
  if (!raw) return std::nullopt;
  auto inflated = std::make_shared<const std::string>(std::move(*raw));
  std::optional<std::string> found = chunk->text_in(*inflated, cycle);
  std::lock_guard lock(mutex_);
  a->inflated_chunk = std::move(chunk);
  a->inflated = std::move(inflated);
  return found;
}

std::optional<DebugView> LiveDebugStore::view(model::Side side, int unum, int cycle) const {
  const std::optional<std::string> t = text(side, unum, cycle);
  if (!t) return std::nullopt;
  DebugView v = parse_debug_message(*t);
  to_server_frame(v, side);
  return v;
}

std::optional<int> LiveDebugStore::newest_cycle(model::Side side, int unum) const {
  Agent* a = agent(side, unum);
  std::lock_guard lock(mutex_);
  if (a == nullptr || a->newest < 0) return std::nullopt;
  return a->newest;
}

LiveDebugCounts LiveDebugStore::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

std::size_t LiveDebugStore::agents() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(agents_.begin(), agents_.end(), [](const auto& a) { return a->newest >= 0; }));
}

std::size_t LiveDebugStore::memory_bytes() const {
  std::lock_guard lock(mutex_);
  std::size_t bytes = 0;
  for (const auto& a : agents_) bytes += a->open_bytes + a->sealed_bytes + (a->inflated ? a->inflated->size() : 0);
  return bytes;
}

std::size_t LiveDebugStore::cycles_kept() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& a : agents_) n += a->open.size() + a->sealed_cycles;
  return n;
}

}  // namespace agentlog
