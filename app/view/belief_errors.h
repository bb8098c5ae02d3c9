#pragma once
// Belief against truth: for one agent, the distance between where it believed each object
// (itself, the ball, every teammate and opponent by number) and where the server had it, at
// every cycle of the game; its summary (median, 90th percentile, the worst cycles) for the
// Agent panel's strip. Computed off the UI thread; read once done.
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "agentlog/debug_message.h"
#include "app/view/agent_mind.h"
#include "app/view/show_source.h"
#include "model/world_state.h"

namespace fieldlens::view {

// Objects: 0 self, 1 ball, 2..12 teammates 1..11, 13..23 opponents 1..11.
inline constexpr int kBeliefObjects = 2 + 2 * model::kMaxPlayersPerSide;
inline constexpr int kBeliefSelf = 0, kBeliefBall = 1;
int belief_teammate(int unum);
int belief_opponent(int unum);
std::string belief_object_name(int object);  // "self", "ball", "teammate 7", "opponent 3"

using BeliefErrors = std::array<float, kBeliefObjects>;  // metres; NaN: not believed or not on the pitch

// One cycle's errors of agent `self`, from its belief and the show (both in the server's frame).
BeliefErrors belief_errors(const agentlog::DebugView& belief, const model::WorldState& truth, model::PlayerRef self);

struct BeliefErrorRow {
  int cycle = 0;
  std::size_t show = 0;  // the first show of the cycle
  BeliefErrors error{};
};

struct BeliefSummary {
  std::size_t samples = 0;  // cycles with a value
  double median = 0, p90 = 0, worst = 0;
  std::vector<BeliefErrorRow> worst_rows;  // up to kWorstShown, worst first
};
inline constexpr std::size_t kWorstShown = 3;
// Median and 90th percentile by nearest rank over the rows with a value for `object`.
BeliefSummary summarize(const std::vector<BeliefErrorRow>& rows, int object);

// The strip's columns over the rows' cycle range: each the largest error of `object` among the
// rows whose cycle falls in it (NaN: none), mapped as cycle_of_column inverts.
std::vector<float> belief_strip_columns(const std::vector<BeliefErrorRow>& rows, int object, int columns);
// The row a column of the strip stands for (the one nearest its cycle); rows must not be empty.
const BeliefErrorRow& row_at_column(const std::vector<BeliefErrorRow>& rows, int column, int columns);

class BeliefErrorSeries {
 public:
  BeliefErrorSeries(std::shared_ptr<const AgentMind> mind, std::shared_ptr<const ShowSource> source,
                    model::PlayerRef player);
  ~BeliefErrorSeries();
  BeliefErrorSeries(const BeliefErrorSeries&) = delete;
  BeliefErrorSeries& operator=(const BeliefErrorSeries&) = delete;

  model::PlayerRef player() const { return player_; }
  const AgentMind* mind() const { return mind_.get(); }
  const ShowSource* source() const { return source_.get(); }
  bool done() const { return done_.load(std::memory_order_acquire); }
  // Every cycle the agent sent a message for that is in the source, in cycle order; empty until done().
  const std::vector<BeliefErrorRow>& rows() const;
  bool wait(int timeout_ms) const;

 private:
  std::shared_ptr<const AgentMind> mind_;
  std::shared_ptr<const ShowSource> source_;
  model::PlayerRef player_;
  std::vector<BeliefErrorRow> rows_;
  std::atomic<bool> done_{false}, stop_{false};
  std::thread worker_;
};

}  // namespace fieldlens::view
