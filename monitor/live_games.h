#pragma once
// A live stream split into games, each its own Timeline: the client's new-game callback
// (GameBoundary's verdict, monitor_client.h) starts the next one and the sink fills the
// newest. The network thread writes; any thread reads the list. `fieldlens record` writes
// one log per game from it; the window lists the earlier games of the session.
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "monitor/game_boundary.h"
#include "monitor/monitor_client.h"
#include "monitor/timeline.h"

namespace monitor {

struct LiveGame {
  std::shared_ptr<Timeline> timeline;  // null once forgotten (keep_earlier)
  std::string began_because;           // empty for the first game
};

class LiveGames {
 public:
  // Keeps the newest game and up to `keep_earlier` before it (each holds its timeline,
  // ~12 MB for a full match); older ones are forgotten, their index stays.
  explicit LiveGames(std::size_t keep_earlier = 8);

  // ---- network thread ----
  // Applies the datagram to the newest game (monitor::apply_datagram).
  std::optional<std::string> apply(std::string_view datagram);
  // Starts a new, empty game; what arrives from now on goes to it.
  void begin_game(const GameVerdict& verdict);

  // ---- any thread ----
  std::size_t count() const;  // games begun, the forgotten ones included
  LiveGame game(std::size_t index) const;  // a null timeline past count() or forgotten
  std::shared_ptr<Timeline> newest() const;

 private:
  std::size_t keep_earlier_;
  std::shared_ptr<Timeline> writing_;  // the newest; only the network thread swaps it
  mutable std::mutex mutex_;           // guards games_
  std::vector<LiveGame> games_;
};

// The sink and new-game callback of a MonitorClient bound to `games`.
DatagramSink live_games_sink(std::shared_ptr<LiveGames> games);
NewGameSink live_games_new_game(std::shared_ptr<LiveGames> games);

// The log of game `number` (1-based) of a recording to `path`: the first keeps `path`,
// later ones get "-N" before the extension (.rcg or .rcg.gz kept):
// "out.rcg.gz" -> "out-2.rcg.gz", "dir.v2/out" -> "dir.v2/out-2".
std::string numbered_log_path(const std::string& path, std::size_t number);

}  // namespace monitor
