// `fieldlens record`: a headless monitor that records a live game to a v6 .rcg[.gz]
// until time_over, N cycles, Ctrl+C or --timeout, closing the file properly in every case.
// A new game on the same port (a restarted server) goes to its own log, NAME-2.rcg, ...
// (--split game), or ends the recording (--split never).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "app/cli/commands.h"
#include "app/cli/record_debug.h"
#include "monitor/live_games.h"
#include "monitor/log_summary.h"
#include "monitor/monitor_client.h"
#include "monitor/rcg_writer.h"
#include "monitor/timeline.h"
#include "text/safe_text.h"

namespace fieldlens::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int) { g_interrupted = 1; }

struct RecordOptions {
  std::string connect = "127.0.0.1:6000";
  std::string out;
  int cycles = 0;        // 0: no limit
  double timeout_s = 0;  // 0: wait for the server for ever
  int version = 5;
  std::string split = "game";  // or "never"
  double silence_s = 2;
  DebugOutOptions debug;  // --debug-out: the agents' debug-server datagrams too
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Team names, paths and the server's text reach the terminal: valid UTF-8, controls escaped,
// long names shortened (text/safe_text.h).
std::string printable(const std::string& text) {
  if (text.empty()) return "?";
  return text::terminal_safe(text::shortened(text, 64));
}
std::string safe(const std::string& text) { return text::terminal_safe(text); }

// Why recording stopped.
enum class Stop { TimeOver, Cycles, Interrupted, Timeout, NewGame };

// The log of one game (main thread). Game 1's file is opened before the client starts, so
// that a bad path fails at once; later ones when their first show arrives.
struct GameLog {
  std::size_t number = 1;
  std::string path;
  std::shared_ptr<const monitor::Timeline> timeline;
  std::unique_ptr<monitor::RcgWriter> writer;

  bool open() {
    writer = std::make_unique<monitor::RcgWriter>();
    if (writer->open(path, ends_with(path, ".gz"))) return true;
    std::fprintf(stderr, "fieldlens record: cannot write '%s': %s\n", safe(path).c_str(), safe(writer->error()).c_str());
    return false;
  }
  // Writes what is new; nothing before the first show, so that a run that never reaches
  // a game leaves no header-only log behind.
  bool sync() {
    if (!timeline || timeline->empty()) return true;
    if (!writer && !open()) return false;
    return writer->sync(*timeline);
  }
  // "game 2: wrote 300 shows (cycles 0..300, TeamL vs TeamR) to out-2.rcg"
  std::string written() const {
    if (!timeline) return "game " + std::to_string(number) + ": not kept";  // (LiveGames' bound)
    const monitor::LogSummary s = monitor::summarize(*timeline);
    return "game " + std::to_string(number) + ": wrote " + std::to_string(writer ? writer->shows_written() : 0) +
           " shows (cycles " + std::to_string(s.first_cycle) + ".." + std::to_string(s.last_cycle) + ", " +
           printable(s.left_team) + " vs " + printable(s.right_team) + ") to " + safe(path);
  }
  // Writes the rest and closes; false (said on stderr) on an I/O error.
  bool finish() {
    const bool synced = sync();
    const bool closed = !writer || writer->close();
    if (synced && closed) return true;
    std::fprintf(stderr, "fieldlens record: writing '%s' failed: %s\n", safe(path).c_str(),
                 writer ? safe(writer->error()).c_str() : "cannot open");
    return false;
  }
};

// Whatever is wrong with the options, named; nothing when they are fine.
std::optional<std::string> usage_error(const RecordOptions& o, const monitor::EndpointParse& endpoint) {
  if (!endpoint.endpoint) return "--connect: " + safe(endpoint.error);
  if (o.out.empty()) return "--out FILE.rcg[.gz] is required";
  if (o.cycles < 0 || o.timeout_s < 0 || !(o.silence_s > 0))
    return "--cycles and --timeout must not be negative, --silence must be positive";
  return std::nullopt;
}

// The end of the recording (time_over, N cycles of a game, a new game with --split never),
// judged on the network thread as each show lands, so that nothing after it reaches the
// timeline and the log ends exactly there. With --split game a new game starts the next.
class EndWatch {
 public:
  EndWatch(const RecordOptions& options, std::shared_ptr<monitor::LiveGames> games)
      : options_(options), games_(std::move(games)), checking_(games_->newest()) {}

  // ---- network thread ----
  std::optional<std::string> on_datagram(std::string_view datagram) {
    if (ended()) return std::nullopt;
    auto error = games_->apply(datagram);
    for (const std::size_t n = checking_->size(); shows_checked_ < n; ++shows_checked_) {
      const model::WorldState w = checking_->world(shows_checked_);
      last_cycle_seen_ = w.cycle;
      cycles_seen_.insert(w.cycle);
      if (w.play_mode == model::PlayMode::TimeOver)
        end(Stop::TimeOver);
      else if (options_.cycles > 0 && cycles_seen_.size() >= static_cast<std::size_t>(options_.cycles))
        end(Stop::Cycles);
    }
    last_cycle_ = last_cycle_seen_;
    return error;
  }
  void on_new_game(const monitor::GameVerdict& verdict) {
    if (ended()) return;
    if (options_.split != "game") {
      new_game_stop_ = "a new game started after cycle " + std::to_string(verdict.previous_cycle) + ": " +
                       printable(verdict.reason) + "; stopping (--split never)";
      end(Stop::NewGame);
      return;
    }
    games_->begin_game(verdict);
    checking_ = games_->newest();
    cycles_seen_.clear();
    shows_checked_ = 0;
  }

  // ---- any thread ----
  bool ended() const { return ended_.load() >= 0; }
  Stop stop() const { return static_cast<Stop>(ended_.load()); }
  int last_cycle() const { return last_cycle_.load(); }
  // Why a new game ended it (--split never); read once ended() says so.
  const std::string& new_game_stop() const { return new_game_stop_; }

 private:
  void end(Stop why) { ended_ = static_cast<int>(why); }

  const RecordOptions& options_;
  std::shared_ptr<monitor::LiveGames> games_;
  std::atomic<int> ended_{-1};
  std::string new_game_stop_;  // written before ended_ is set
  std::shared_ptr<const monitor::Timeline> checking_;
  std::set<int> cycles_seen_;  // of the game being checked
  std::size_t shows_checked_ = 0;
  int last_cycle_seen_ = -1;
  std::atomic<int> last_cycle_{-1};
};

// Ctrl+C (and a plain kill) end the recording, not the process: the file still gets its last
// shows and the gzip trailer. The handlers before are back when this goes.
class InterruptGuard {
 public:
  InterruptGuard() {
    struct sigaction action {};
    action.sa_handler = on_sigint;
    sigemptyset(&action.sa_mask);
    g_interrupted = 0;
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// The main thread's side: writes each game's log as it fills, says progress and waiting,
// and finds out when to stop.
class Recording {
 public:
  Recording(const RecordOptions& options, std::shared_ptr<monitor::LiveGames> games, const EndWatch& watch,
            const monitor::MonitorClient& client, std::string where)
      : options_(options), games_(std::move(games)), watch_(watch), client_(client), where_(std::move(where)),
        log_{1, options.out, games_->newest(), nullptr} {}

  bool open_first_log() { return log_.open(); }
  void close_first_log() { log_.writer->close(); }

  // Until a stop: every 20 ms, the logs written up to date and the connection watched.
  Stop run() {
    for (;;) {
      if (g_interrupted) return Stop::Interrupted;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!write_logs()) return Stop::Interrupted;  // (said; what was written is closed)
      if (watch_.ended()) return watch_.stop();
      if (const auto timeout = watch_connection()) return *timeout;
    }
  }

  // After run(): the last log closed and what happened said; the exit code.
  int finish(Stop stop) {
    const bool finished = log_.finish() && !write_failed_;
    const bool wrote = log_.writer && log_.writer->shows_written() > 0;
    if (wrote || stop != Stop::Timeout) progress(true);
    if (!finished) return kExitFailure;
    switch (stop) {
      case Stop::TimeOver: std::fprintf(stderr, "time_over: "); break;
      case Stop::Cycles: std::fprintf(stderr, "%d cycles: ", options_.cycles); break;
      case Stop::Interrupted: std::fprintf(stderr, "interrupted: "); break;
      case Stop::NewGame: std::fprintf(stderr, "%s\n", watch_.new_game_stop().c_str()); break;
      case Stop::Timeout: {
        const monitor::ClientStatus st = client_.status();
        std::fprintf(stderr, "fieldlens record: no server answered at %s within %g s (%s)\n", where_.c_str(),
                     options_.timeout_s, st.last_error.empty() ? "no reply" : safe(st.last_error).c_str());
        if (wrote) std::fprintf(stderr, "%s\n", log_.written().c_str());
        return kExitFailure;
      }
    }
    std::fprintf(stderr, "%s\n", log_.written().c_str());
    return kExitOk;
  }

 private:
  // The network thread moved on to the next game: this one is complete. Close its log and
  // go on with the next game's. False on a write error.
  bool write_logs() {
    while (!write_failed_ && log_.number < games_->count()) {
      if (!log_.finish()) {
        write_failed_ = true;
        break;
      }
      if (tty_) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "%s\n", log_.written().c_str());
      const monitor::LiveGame next = games_->game(log_.number);
      log_ = GameLog{log_.number + 1, monitor::numbered_log_path(options_.out, log_.number + 1), next.timeline, nullptr};
      std::fprintf(stderr, "new game: %s; recording it to %s\n", printable(next.began_because).c_str(),
                   safe(log_.path).c_str());
    }
    if (write_failed_ || !log_.sync()) write_failed_ = true;
    return !write_failed_;
  }

  // Says "waiting for server" once it has been away a moment, and progress while connected;
  // a stop when --timeout ran out.
  std::optional<Stop> watch_connection() {
    const monitor::ClientStatus st = client_.status();
    const auto now = Clock::now();
    if (st.state == monitor::ConnectionState::Connected) {
      not_connected_since_ = now;
      said_waiting_ = false;
      if (now - last_progress_ > std::chrono::milliseconds(tty_ ? 200 : 2000)) {
        progress(false);
        last_progress_ = now;
      }
      return std::nullopt;
    }
    // A server that is there answers within milliseconds: say nothing for that.
    if (!said_waiting_ && now - not_connected_since_ > std::chrono::milliseconds(300)) {
      std::fprintf(stderr, "%swaiting for server at %s ...\n", tty_ ? "\r\033[K" : "", where_.c_str());
      said_waiting_ = true;
    }
    if (options_.timeout_s > 0 && now - not_connected_since_ > std::chrono::duration<double>(options_.timeout_s))
      return Stop::Timeout;
    return std::nullopt;
  }

  void progress(bool final_line) const {
    const monitor::ClientStatus st = client_.status();
    const int cycle = watch_.last_cycle();
    const std::string game = log_.number > 1 ? "game " + std::to_string(log_.number) + "  " : "";
    const unsigned long long dropped = st.duplicates + st.late;
    std::fprintf(stderr, "%s%scycle %s  shows %zu  datagrams %llu  bytes %llu%s%s%s", tty_ ? "\r\033[K" : "",
                 game.c_str(), cycle < 0 ? "-" : std::to_string(cycle).c_str(),
                 log_.writer ? log_.writer->shows_written() : 0, static_cast<unsigned long long>(st.datagrams),
                 static_cast<unsigned long long>(st.bytes),
                 dropped ? ("  dropped " + std::to_string(dropped)).c_str() : "",
                 final_line ? "" : (st.compression ? "  [zlib]" : ""), final_line || !tty_ ? "\n" : "");
    std::fflush(stderr);
  }

  using Clock = std::chrono::steady_clock;
  const RecordOptions& options_;
  std::shared_ptr<monitor::LiveGames> games_;
  const EndWatch& watch_;
  const monitor::MonitorClient& client_;
  std::string where_;
  GameLog log_;
  const bool tty_ = ::isatty(STDERR_FILENO) != 0;
  Clock::time_point not_connected_since_ = Clock::now();
  Clock::time_point last_progress_{};
  bool said_waiting_ = false;
  bool write_failed_ = false;
};

int record(const RecordOptions& o) {
  const monitor::EndpointParse endpoint = monitor::parse_endpoint(o.connect, 6000);
  if (const auto error = usage_error(o, endpoint)) {
    std::fprintf(stderr, "fieldlens record: %s\n", error->c_str());
    return kExitBadUsage;
  }
  // Two earlier games kept: the main thread takes each game's timeline when it sees it
  // begin, well before two more could.
  auto games = std::make_shared<monitor::LiveGames>(2);
  EndWatch watch(o, games);
  monitor::MonitorClientOptions client_options;
  client_options.server = *endpoint.endpoint;
  client_options.version = o.version;
  client_options.silence_threshold =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(o.silence_s));
  monitor::MonitorClient client(
      client_options, [&watch](std::string_view datagram) { return watch.on_datagram(datagram); },
      [&watch](const monitor::GameVerdict& verdict) { watch.on_new_game(verdict); });
  Recording recording(o, games, watch, client, monitor::to_string(*endpoint.endpoint));
  if (!recording.open_first_log()) return kExitFailure;

  std::unique_ptr<DebugRecording> debug;
  if (!o.debug.path.empty()) {
    std::string error;
    if (!(debug = DebugRecording::start(o.debug, endpoint.endpoint->ip, error))) {
      std::fprintf(stderr, "fieldlens record: %s\n", safe(error).c_str());
      recording.close_first_log();
      return kExitFailure;
    }
  }
  Stop stop = Stop::Interrupted;
  {
    const InterruptGuard interrupts;
    if (!client.start()) {
      std::fprintf(stderr, "fieldlens record: %s\n", safe(client.status().last_error).c_str());
      recording.close_first_log();
      return kExitFailure;
    }
    stop = recording.run();
    client.stop();  // (dispbye)
  }
  const int rc = recording.finish(stop);
  return debug && !debug->finish() ? kExitFailure : rc;
}

}  // namespace

void add_record_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<RecordOptions>();
  CLI::App* cmd = root.add_subcommand(
      "record", "Record a live game from rcssserver to a v6 game log (.rcg or .rcg.gz)");
  cmd->footer(
      "Recording stops at the first time_over, as rcssmonitor-style recorders do. A new game on\n"
      "the same port before that (a restarted server: a fresh handshake after a silence, the\n"
      "cycle going back, other team names) goes to NAME-2.rcg[.gz], NAME-3 ... with --split game,\n"
      "or ends the recording with --split never. --cycles counts each game's cycles.");
  cmd->add_option("--connect", options->connect, "Server as HOST[:PORT] (port defaults to 6000)")
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Log to write; gzip when it ends in .gz")->required();
  cmd->add_option("--cycles", options->cycles, "Stop after N cycles of a game (default: until time_over)");
  cmd->add_option("--timeout", options->timeout_s,
                  "Give up (exit 1) when no server answers for S seconds (default: keep trying)");
  cmd->add_option("--version", options->version, "Monitor protocol version (1, 2: binary; 3, 4 or 5: text)")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->add_option("--split", options->split,
                  "game: each new game to its own log, NAME-2.rcg ...; never: stop at a new game")
      ->check(CLI::IsMember({"game", "never"}))
      ->capture_default_str();
  cmd->add_option("--silence", options->silence_s,
                  "Seconds without a datagram before the server counts as gone and is asked again")
      ->capture_default_str();
  add_debug_out_options(*cmd, options->debug);
  cmd->callback([&run, options] { run = [options] { return record(*options); }; });
}

}  // namespace fieldlens::cli
