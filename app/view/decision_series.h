#pragma once
// The ball holder's decision at every show of a timeline, for the strip under the scrubber:
// possession, the holder, its action (shoot / pass / dribble / hold) and its S. Computed off
// the UI thread (decide_all is ~9 us a show, a whole game ~80 ms) and extended as a live
// timeline grows; the UI only reads what is already there.
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/view/show_source.h"
#include "model/ball_course.h"
#include "model/formation.h"
#include "model/model_params.h"
#include "model/offense.h"
#include "model/world_decisions.h"
#include "monitor/append_only_array.h"

namespace fieldlens::view {

struct ShowDecision {
  int cycle = 0;
  std::optional<model::Side> possession;
  std::optional<model::PlayerRef> holder;
  std::optional<model::OffensiveAction> action;           // the holder's
  std::optional<int> pass_to;                             // unum, when action is Pass
  double holder_s = std::numeric_limits<double>::quiet_NaN();  // S at the holder; NaN without one
  // The recorded ball's course ends in the goal this side attacks (a shot, as played).
  std::optional<model::Side> ball_into_goal;
  bool operator==(const ShowDecision&) const = default;
};

// What decide_all needs besides the world.
struct SeriesConfig {
  std::array<model::Formation, 2> formations;  // by side_index
  model::ModelParams params;
};

// One show's entry, from decide_all (pure).
ShowDecision show_decision(const model::WorldState& world, const model::FieldGeometry& field,
                           const model::PlayerTypes& types, const SeriesConfig& config);

// "shoot", "pass to 9", "dribble", "hold", or "no possession".
std::string describe(const ShowDecision& decision);

// One worker thread appends show_decision() of source[size()..] until the destructor; any
// thread reads entries below size() without locks. Holds the source so it outlives the worker.
// A series made `held` computes nothing until resume(): the window holds its strip's series
// while it launches, so the ~90 ms of decide_all do not compete with the log and the GL
// context for the two cores (94444cc:BENCHMARKS.md "App: launch").
class DecisionSeries {
 public:
  DecisionSeries(std::shared_ptr<const ShowSource> source, SeriesConfig config, bool held = false);
  ~DecisionSeries();
  DecisionSeries(const DecisionSeries&) = delete;
  DecisionSeries& operator=(const DecisionSeries&) = delete;

  std::size_t size() const { return entries_.size(); }
  const ShowDecision& operator[](std::size_t index) const { return entries_[index]; }
  const ShowSource& source() const { return *source_; }
  const SeriesConfig& config() const { return config_; }
  // Waits until size() >= count or `timeout_ms` passed; true when it got there.
  bool wait_for(std::size_t count, int timeout_ms) const;
  // Lets a held series start (no effect on one already running).
  void resume();
  bool held() const;

 private:
  void run();
  static constexpr int kChunkBits = 12;
  static constexpr std::size_t kMaxChunks = 64;  // 262,144 shows: far beyond a game with penalties

  std::shared_ptr<const ShowSource> source_;
  SeriesConfig config_;
  monitor::detail::AppendOnlyArray<ShowDecision, kChunkBits, kMaxChunks> entries_;
  mutable std::mutex mutex_;
  mutable std::condition_variable progress_;
  bool stop_ = false;
  bool held_ = false;
  std::thread worker_;
};

}  // namespace fieldlens::view
