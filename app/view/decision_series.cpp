#include "app/view/decision_series.h"

#include <algorithm>
#include <chrono>

namespace fieldlens::view {

ShowDecision show_decision(const model::WorldState& world, const model::FieldGeometry& field,
                           const model::PlayerTypes& types, const SeriesConfig& config) {
  ShowDecision out;
  out.cycle = world.cycle;
  out.ball_into_goal = model::heading_into_goal(world.ball, field);
  const model::WorldDecisions all = model::decide_all(world, field, types, config.formations, config.params);
  out.possession = all.possession.side;
  if (!all.holder) return out;
  out.holder = all.holder->player;
  if (const model::PlayerDecision* d = all.find(all.holder->player); d && d->offense) {
    out.action = d->offense->action;
    out.holder_s = d->offense->own.s;
    if (d->offense->chosen_pass) out.pass_to = d->offense->passes[*d->offense->chosen_pass].teammate.unum;
  }
  return out;
}

std::string describe(const ShowDecision& decision) {
  if (!decision.possession) return "no possession";
  if (!decision.action) return "no decision";
  switch (*decision.action) {
    case model::OffensiveAction::Shoot: return "shoot";
    case model::OffensiveAction::Pass:
      return decision.pass_to ? "pass to " + std::to_string(*decision.pass_to) : "pass";
    case model::OffensiveAction::Dribble: return "dribble";
    case model::OffensiveAction::Hold: return "hold";
  }
  return "hold";
}

DecisionSeries::DecisionSeries(std::shared_ptr<const ShowSource> source, SeriesConfig config, bool held)
    : source_(std::move(source)), config_(std::move(config)), held_(held), worker_([this] { run(); }) {}

DecisionSeries::~DecisionSeries() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  progress_.notify_all();
  worker_.join();
}

bool DecisionSeries::wait_for(std::size_t count, int timeout_ms) const {
  std::unique_lock lock(mutex_);
  return progress_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return size() >= count; });
}

void DecisionSeries::resume() {
  {
    std::lock_guard lock(mutex_);
    held_ = false;
  }
  progress_.notify_all();
}

bool DecisionSeries::held() const {
  std::lock_guard lock(mutex_);
  return held_;
}

void DecisionSeries::run() {
  {
    std::unique_lock lock(mutex_);
    progress_.wait(lock, [&] { return stop_ || !held_; });
  }
  // Batches keep the geometry / types reads (a mutex in the timeline) off the per-show path;
  // a live timeline's params may still arrive, so they are read again for every batch.
  constexpr std::size_t kBatch = 256;
  int idle_ms = 20;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      if (stop_) return;
    }
    const std::size_t done = entries_.size();
    const std::size_t available = source_->size();
    if (done >= available) {
      std::unique_lock lock(mutex_);
      // New shows come without a signal (the writer is the log loader or the live client):
      // look again shortly, less and less often while none come (a finished log), so an
      // idle window does not wake 50 times a second. A live game adds 10 shows a second.
      progress_.wait_for(lock, std::chrono::milliseconds(idle_ms), [&] { return stop_; });
      idle_ms = std::min(idle_ms * 2, 320);
      continue;
    }
    idle_ms = 20;
    const model::FieldGeometry field = source_->geometry();
    const model::PlayerTypes types = source_->player_types();
    const std::size_t end = std::min(available, done + kBatch);
    for (std::size_t i = done; i < end; ++i) {
      if (!entries_.push_back(show_decision(source_->world(i), field, types, config_))) {
        std::unique_lock lock(mutex_);  // full: nothing more to do until stopped
        progress_.wait(lock, [&] { return stop_; });
        return;
      }
    }
    {
      std::lock_guard lock(mutex_);  // so a waiter cannot miss the notification
    }
    progress_.notify_all();
  }
}

}  // namespace fieldlens::view
