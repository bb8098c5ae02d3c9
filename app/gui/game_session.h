#pragma once
// Where the window's shows come from: the sample, a log loading in the background (the
// timeline fills while the first shows are already on screen), or a live server through
// monitor::MonitorClient. The views read it through a TimelineSource; they never know which.
// A live connection holds one timeline per game (monitor::LiveGames): when the server
// starts a new game, the live view moves on to it and the earlier game stays reachable.
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "app/gui/debug_port.h"
#include "app/view/timeline_source.h"
#include "monitor/live_games.h"
#include "monitor/monitor_client.h"
#include "monitor/rcg_writer.h"
#include "monitor/timeline.h"

namespace fieldlens::gui {

class GameSession {
 public:
  GameSession();
  ~GameSession();

  void open_sample();
  // Starts loading `path` on a thread; false (and error) when the file cannot be read.
  // `parse_threads` as monitor::load_rcg_bytes_into's (0: one per core).
  bool open_log(const std::string& path, std::string& error, unsigned parse_threads = 0);
  // HOST[:PORT] as a monitor of protocol `monitor_version` (1, 2 binary; 3..5 text); false
  // (and error) when the address is bad or the socket cannot open. `silence`: the client's
  // threshold before it asks the server again (MonitorClientOptions::silence_threshold).
  bool connect(const std::string& host_port, std::string& error, int monitor_version = 5,
               std::chrono::milliseconds silence = std::chrono::milliseconds(2000));
  // Ends the connection; the game on screen stays, as a log, and joins earlier_games().
  void disconnect();
  // Whether the live client asks a silent server again (on by default; rcssmonitor's
  // --auto-reconnect). Applies to the next connect().
  void set_auto_reconnect(bool on) { auto_reconnect_ = on; }
  // Where connect() also listens for the agents' debug-server messages (--debug-port): nothing
  // (the default) for nowhere, port 0 for any free port. Applies to the next connect(); a port
  // that cannot open is an error to show once (take_error) and the connection goes on without.
  void set_debug_port(std::optional<monitor::UdpEndpoint> bind) { debug_bind_ = bind; }
  // The agents' messages of the live session, for the Agent panel and the belief layer;
  // nullptr when no debug port opened. Still readable after disconnect, until the next connect.
  const agentlog::DebugViewSource* debug_views() const { return debug_.store.get(); }
  std::shared_ptr<const agentlog::LiveDebugStore> debug_store() const { return debug_.store; }
  // The port listened on, while listening.
  std::optional<monitor::UdpEndpoint> debug_endpoint() const;
  // "debug port 127.0.0.1:6032: 22 agents, 9891 messages (0 rejected, 0 foreign)"; "" when none.
  std::string debug_status_line() const { return debug_port_status(debug_); }
  // One world as the whole timeline (a what-if scene's base, the sandbox), labelled `label`.
  void open_world(const model::WorldState& world, const model::FieldGeometry& field,
                  const model::PlayerTypes& types, std::string label);

  const view::ShowSource& source() const { return *source_; }
  const monitor::Timeline& timeline() const { return *timeline_; }
  // The same timeline, for work that must keep it alive off the UI thread (decision series).
  std::shared_ptr<const monitor::Timeline> shared_timeline() const { return timeline_; }
  std::string label() const { return label_; }
  // Connected, and the live game is on screen (not an earlier one).
  bool live() const { return client_ != nullptr && timeline_ == live_; }
  bool connected() const { return client_ != nullptr; }
  bool loading() const { return loading_.load(); }
  // Called on the loader thread when a log opened after this call has loaded or failed
  // (the window wakes its loop with it).
  void on_loaded(std::function<void()> callback) { on_loaded_ = std::move(callback); }
  // "connected to 127.0.0.1:6000, 2 ms" / "waiting for server ..." / "loading 1234 shows".
  std::string status_line() const;
  // A load error to show once (taken).
  std::optional<std::string> take_error();
  bool send(const std::string& command);
  // The server's ok / error / warning replies since the last call (none when not live).
  std::vector<monitor::ServerReply> take_replies();

  // Recording the live game to a v6 log (monitor::RcgWriter): start, keep it in sync each
  // frame, stop. start_recording fails (error) when the file cannot be created.
  bool start_recording(const std::string& path, std::string& error);
  void sync_recording();
  void stop_recording();
  bool recording() const { return writer_ != nullptr; }
  std::string recording_path() const { return recording_path_; }

  // ---- the games of this run: each live game that ended (a new one began, or the
  // connection closed), oldest first, the last kEarlierGamesKept ----
  static constexpr std::size_t kEarlierGamesKept = 8;
  // Once per loop turn: takes in a game the server started since the last call. The live
  // view moves on to it (true: the shown source changed) unless an earlier game is on
  // screen; a recording of the live game closes its file and goes on in NAME-2.rcg ...
  bool follow_new_game();
  // "HeliosNorth 4 - 5 HeliosSouth, cycles 0..8000 (9316 shows)", valid UTF-8.
  std::vector<std::string> earlier_games() const;
  // Shows earlier game `index` as a log while the live game goes on filling; false past the list.
  bool show_earlier_game(std::size_t index);
  std::optional<std::size_t> shown_earlier_game() const;
  void back_to_live();  // connected: the live game on screen again

 private:
  void replace(std::shared_ptr<monitor::Timeline> timeline, std::string label);
  void join_loader();
  void keep_earlier_game(std::shared_ptr<monitor::Timeline> timeline);
  void open_debug(std::uint32_t server_ip);

  struct EarlierGame {
    std::shared_ptr<monitor::Timeline> timeline;
    std::string label;
  };

  std::shared_ptr<monitor::Timeline> timeline_;
  std::unique_ptr<view::TimelineSource> source_;
  std::string label_;
  std::thread loader_;
  std::atomic<bool> loading_{false};
  std::function<void()> on_loaded_;
  std::shared_ptr<std::optional<std::string>> pending_error_;
  std::unique_ptr<monitor::MonitorClient> client_;
  std::shared_ptr<monitor::LiveGames> games_;
  std::shared_ptr<monitor::Timeline> live_;  // the live game (games_->newest() as last taken in)
  std::size_t games_taken_ = 0;              // games_->count() then
  std::deque<EarlierGame> earlier_;
  std::unique_ptr<monitor::RcgWriter> writer_;
  std::shared_ptr<const monitor::Timeline> recorded_;  // what writer_ writes
  std::string recording_path_, recording_first_path_;
  std::size_t recording_game_ = 1;  // of the recording: its file is numbered_log_path(first, n)
  std::string server_label_;
  bool auto_reconnect_ = true;
  std::optional<monitor::UdpEndpoint> debug_bind_;
  DebugPort debug_;
};

}  // namespace fieldlens::gui
