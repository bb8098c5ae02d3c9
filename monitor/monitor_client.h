#pragma once
// The live monitor client: connects to rcssserver over UDP the way a monitor must
// (dispinit with NUL to the init port, everything later to the dedicated port the first
// reply came from), runs its own network thread that drains the socket in a tight loop and
// hands each accepted datagram (inflated when zlib) to a sink, notices silence, reconnects
// with back-off, and says goodbye with (dispbye). Shows pass a GameBoundary on the way:
// network copies and late datagrams are dropped (and counted), and a new game (a
// restarted server) is announced to a second callback before its first datagram reaches
// the sink. The UI reads status() and drains take_replies() from its own thread; commands
// are queued with send().
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "monitor/game_boundary.h"
#include "monitor/monitor_commands.h"
#include "monitor/udp_socket.h"

namespace monitor {

class Timeline;

enum class ConnectionState {
  Disconnected,  // not started, stopped, or refused for good (illegal_client_version)
  Connecting,    // dispinit sent, no reply yet (retried with back-off)
  Connected,     // datagrams arriving from the dedicated port
  Waiting,       // was connected, silent for longer than the threshold; re-sending dispinit
};
std::string_view connection_state_name(ConnectionState state);

struct MonitorClientOptions {
  UdpEndpoint server{kLoopbackIp, 6000};  // the init port
  int version = 5;                        // (dispinit version N)
  std::chrono::milliseconds silence_threshold{2000};
  std::chrono::milliseconds retry_initial{500};  // dispinit re-send back-off: doubles...
  std::chrono::milliseconds retry_max{8000};     // ...up to this
  int receive_buffer_bytes = 32 << 20;           // asked for; status() says what was granted
  // After a silence, ask the server again (rcssmonitor's --auto-reconnect). Off: the client
  // gives up (Disconnected, later datagrams ignored) once the server has been silent.
  bool reconnect = true;
};

struct ClientStatus {
  ConnectionState state = ConnectionState::Disconnected;
  UdpEndpoint server;                   // init address
  std::optional<UdpEndpoint> dedicated;  // learned from the first reply
  std::uint64_t datagrams = 0;          // accepted from the server's stream (to the sink, but
                                        // for the duplicates and late ones below)
  std::uint64_t bytes = 0;              // their size on the wire
  std::uint64_t ignored = 0;            // from any other address or port
  std::uint64_t sink_errors = 0;        // datagrams the sink (decoder) rejected
  std::uint64_t connects = 0;           // handshakes that got a reply (1 + reconnects)
  std::uint64_t games = 0;              // games seen: 1 from the first show, +1 per new game
  std::uint64_t duplicates = 0;         // copies of the last play_on show, dropped
  std::uint64_t late = 0;               // shows a few cycles older than the newest, dropped
  std::uint64_t commands_sent = 0;      // besides dispinit/dispbye
  // Latency: handshake_rtt_ms is the time from a dispinit to the first datagram of the
  // reply; reply_rtt_ms the time from the last command to an ok/error/warning reply that
  // came within 1 s of it. interval_ms / jitter_ms: time between consecutive shows (one
  // per cycle, 100 ms on a live server) smoothed 0.9/0.1, and the smoothed absolute
  // deviation of each interval from it.
  std::optional<double> handshake_rtt_ms;
  std::optional<double> reply_rtt_ms;
  double interval_ms = 0;
  double jitter_ms = 0;
  int receive_buffer_bytes = 0;  // what the kernel granted
  bool compression = false;      // the server zlib-compresses (after (ok compression N))
  std::string last_error;
};

// Called on the network thread with each accepted datagram as text (trailing NUL kept,
// zlib already inflated). Returns an error to count (e.g. an undecodable show), or nullopt.
using DatagramSink = std::function<std::optional<std::string>(std::string_view datagram)>;

// A sink that applies each datagram to `timeline` (monitor::apply_datagram).
DatagramSink timeline_sink(std::shared_ptr<Timeline> timeline);

// Called on the network thread when GameBoundary says a new game begins: after a show of
// the old game and before any datagram of the new one (its server_param or first show)
// reaches the sink.
using NewGameSink = std::function<void(const GameVerdict& verdict)>;

class MonitorClient {
 public:
  MonitorClient(MonitorClientOptions options, DatagramSink sink, NewGameSink on_new_game = {});
  ~MonitorClient();  // stop()
  MonitorClient(const MonitorClient&) = delete;
  MonitorClient& operator=(const MonitorClient&) = delete;

  // Opens the socket and starts the network thread; false (and last_error) when the
  // socket cannot be opened. Starting twice does nothing.
  bool start();
  // Sends (dispbye) to the dedicated port (if one is known), stops the thread. Idempotent.
  void stop();

  // Queues a command (text without NUL; see monitor_commands.h). Sent as soon as the
  // dedicated port is known, zlib-compressed if the server compresses. False if stopped.
  bool send(std::string command);

  ClientStatus status() const;
  // Every reply and error since the last call, oldest first (ok/error/warning wrapped in
  // msg, and the bare errors the init port sends).
  std::vector<ServerReply> take_replies();

 private:
  struct Shared;
  void run();
  MonitorClientOptions options_;
  DatagramSink sink_;
  NewGameSink on_new_game_;
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
};

// zlib helpers for the `(compression N)` mode: each datagram is its own zlib stream that
// ends in a sync flush (no stream end), in both directions.
bool looks_like_zlib(std::string_view datagram);
std::optional<std::string> inflate_datagram(std::string_view datagram);
std::string deflate_datagram(std::string_view text, int level = 6);

}  // namespace monitor
