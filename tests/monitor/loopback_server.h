#pragma once
// A fake rcssserver for monitor tests: binds an init port on 127.0.0.1, waits for
// (dispinit ...), answers from a NEW socket (the dedicated port) and plays a real capture's
// datagrams from it, with their recorded spacing scaled by a speed factor or as fast as
// possible. It answers a dispinit re-sent by a known client with the bare
// (error only_init_allowed_on_init_port), can go silent and come back (same port) or
// restart (new dedicated port, fresh dispinit expected, the init datagrams re-sent, then
// the rest of the capture), or become a NEW server playing another capture from its start
// on the same init port (a server stopped and another match started), and records
// everything the client sent.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/capture_file.h"
#include "monitor/udp_socket.h"

namespace monitor::testing {

struct ReceivedCommand {
  UdpEndpoint from;
  bool on_init_port = false;  // else on the dedicated port
  bool compressed = false;    // arrived as a zlib stream (text below is inflated)
  std::string text;           // as sent, NUL included
};

struct LoopbackOptions {
  double speed = 0;  // 0: as fast as possible; 50: 50x the recorded spacing
};

class LoopbackServer {
 public:
  using Options = LoopbackOptions;
  explicit LoopbackServer(std::vector<CaptureRecord> records, Options options = {});
  ~LoopbackServer();
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  bool start();  // binds the init port; false when it cannot
  UdpEndpoint init_endpoint() const;
  std::uint16_t dedicated_port() const;  // 0 before a dispinit

  std::size_t records_sent() const;  // of the capture now playing
  std::size_t record_count() const;
  // Go silent once `n` records are out (the client stays registered).
  void pause_at(std::size_t n);
  void resume();   // carry on from the same dedicated port
  void resume_until(std::size_t n);  // resume(), silent again once `n` records are out
  void restart();  // forget the client, close the dedicated port; a new dispinit opens a
                   // new one, the init datagrams go again, then the rest of the capture
  // Like restart(), but the next dispinit meets a new server playing `records` from the
  // first (its own init datagrams included): a second game on the same port.
  void restart_with(std::vector<CaptureRecord> records);
  // Sends `bytes` to the client from the init port / from a third socket.
  void send_from_init_port(const std::string& bytes);
  void send_from_stray_port(const std::string& bytes);
  // From another address of the loopback net (127.0.0.2); false when it cannot bind there.
  bool send_from_foreign_address(const std::string& bytes);

  std::vector<ReceivedCommand> received() const;
  // Waits until `done(received())` or the timeout; true when it became true.
  bool wait_for_received(const std::function<bool(const std::vector<ReceivedCommand>&)>& done,
                         std::chrono::milliseconds timeout) const;
  bool wait_for_sent(std::size_t n, std::chrono::milliseconds timeout) const;

 private:
  void run();
  void handle(bool on_init_port, const UdpEndpoint& from, std::string bytes);
  void send_due();

  std::vector<CaptureRecord> records_;
  std::vector<std::size_t> init_records_;  // server_param, player_param, player_type
  Options options_;
  UdpSocket init_socket_, stray_socket_;
  std::optional<UdpSocket> foreign_socket_;
  std::optional<UdpSocket> dedicated_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<UdpEndpoint> client_;
  std::vector<ReceivedCommand> received_;
  std::size_t next_ = 0;             // next capture record to send
  std::size_t replay_init_ = 0;      // init records still to re-send after a restart
  std::size_t pause_at_ = SIZE_MAX;
  bool restarted_ = false;
  bool replay_init_on_restart_ = true;  // restart(); restart_with() plays its own
  std::chrono::steady_clock::time_point started_;
  double t_origin_ = 0;  // recorded t that maps to started_
  bool stop_ = false;
  std::thread thread_;
};

// Full path of a fixture, or nullopt when the fixtures folder or file is absent.
std::optional<std::string> fixture_path(const std::string& name);

}  // namespace monitor::testing
