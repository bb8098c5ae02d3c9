#include "monitor/live_games.h"

#include "monitor/message_decoder.h"

namespace monitor {
namespace {

// A live game can go on for ever (a trainer's session): its timeline keeps the last hour in
// memory and spills the rest (live_memory_bound).
std::shared_ptr<Timeline> live_timeline() {
  auto timeline = std::make_shared<Timeline>();
  timeline->set_memory_bound(live_memory_bound());
  return timeline;
}

}  // namespace

LiveGames::LiveGames(std::size_t keep_earlier)
    : keep_earlier_(keep_earlier), writing_(live_timeline()) {
  games_.push_back(LiveGame{writing_, {}});
}

std::optional<std::string> LiveGames::apply(std::string_view datagram) {
  const DecodeOutcome outcome = apply_datagram(datagram, *writing_);
  if (outcome.kind == DecodeOutcome::Error) return outcome.detail;
  return std::nullopt;
}

void LiveGames::begin_game(const GameVerdict& verdict) {
  writing_ = live_timeline();
  std::lock_guard lock(mutex_);
  games_.push_back(LiveGame{writing_, verdict.reason});
  // Forget the oldest beyond the bound (a reader holding one keeps it alive).
  if (games_.size() > keep_earlier_ + 1) games_[games_.size() - keep_earlier_ - 2].timeline.reset();
}

std::size_t LiveGames::count() const {
  std::lock_guard lock(mutex_);
  return games_.size();
}

LiveGame LiveGames::game(std::size_t index) const {
  std::lock_guard lock(mutex_);
  return index < games_.size() ? games_[index] : LiveGame{};
}

std::shared_ptr<Timeline> LiveGames::newest() const {
  std::lock_guard lock(mutex_);
  return games_.back().timeline;
}

DatagramSink live_games_sink(std::shared_ptr<LiveGames> games) {
  return [games = std::move(games)](std::string_view datagram) { return games->apply(datagram); };
}

NewGameSink live_games_new_game(std::shared_ptr<LiveGames> games) {
  return [games = std::move(games)](const GameVerdict& verdict) { games->begin_game(verdict); };
}

std::string numbered_log_path(const std::string& path, std::size_t number) {
  if (number <= 1) return path;
  // The extension is looked for in the file name only, not in a folder above it.
  const std::size_t name_at = path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1;
  std::string_view name = std::string_view(path).substr(name_at);
  std::size_t ext = name.size();
  for (const std::string_view suffix : {".gz", ".rcg"})
    if (name.substr(0, ext).ends_with(suffix) && ext > suffix.size()) ext -= suffix.size();
  const std::size_t at = name_at + ext;
  return path.substr(0, at) + "-" + std::to_string(number) + path.substr(at);
}

}  // namespace monitor
