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
#include <set>
#include <string>
#include <thread>

#include "app/cli/commands.h"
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

int record(const RecordOptions& o) {
  using Clock = std::chrono::steady_clock;
  const monitor::EndpointParse endpoint = monitor::parse_endpoint(o.connect, 6000);
  if (!endpoint.endpoint) {
    std::fprintf(stderr, "fieldlens record: --connect: %s\n", safe(endpoint.error).c_str());
    return kExitBadUsage;
  }
  if (o.out.empty()) {
    std::fprintf(stderr, "fieldlens record: --out FILE.rcg[.gz] is required\n");
    return kExitBadUsage;
  }
  if (o.cycles < 0 || o.timeout_s < 0 || !(o.silence_s > 0)) {
    std::fprintf(stderr, "fieldlens record: --cycles and --timeout must not be negative, --silence must be positive\n");
    return kExitBadUsage;
  }
  const bool split = o.split == "game";

  // Two earlier games kept: the main thread takes each game's timeline when it sees it
  // begin, well before two more could.
  auto games = std::make_shared<monitor::LiveGames>(2);
  GameLog log{1, o.out, games->newest(), nullptr};
  if (!log.open()) return kExitFailure;

  monitor::MonitorClientOptions client_options;
  client_options.server = *endpoint.endpoint;
  client_options.version = o.version;
  client_options.silence_threshold =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(o.silence_s));
  // The end (time_over, N cycles of a game, a new game with --split never) is judged on
  // the network thread as each show lands, so that nothing after it reaches the timeline
  // and the log ends exactly there.
  std::atomic<int> ended{-1};    // a Stop once decided
  std::string new_game_stop;     // written before `ended` is set, read after
  std::shared_ptr<const monitor::Timeline> checking = games->newest();  // network thread only
  std::set<int> cycles_seen;     // of the game being checked
  std::size_t shows_checked = 0;
  int last_cycle_seen = -1;
  std::atomic<int> last_cycle{-1};
  auto sink = [&](std::string_view datagram) -> std::optional<std::string> {
    if (ended.load() >= 0) return std::nullopt;
    auto error = games->apply(datagram);
    for (const std::size_t n = checking->size(); shows_checked < n; ++shows_checked) {
      const model::WorldState w = checking->world(shows_checked);
      last_cycle_seen = w.cycle;
      cycles_seen.insert(w.cycle);
      if (w.play_mode == model::PlayMode::TimeOver)
        ended = static_cast<int>(Stop::TimeOver);
      else if (o.cycles > 0 && cycles_seen.size() >= static_cast<std::size_t>(o.cycles))
        ended = static_cast<int>(Stop::Cycles);
    }
    last_cycle = last_cycle_seen;
    return error;
  };
  auto on_new_game = [&](const monitor::GameVerdict& verdict) {
    if (ended.load() >= 0) return;
    if (!split) {
      new_game_stop = "a new game started after cycle " + std::to_string(verdict.previous_cycle) + ": " +
                      printable(verdict.reason) + "; stopping (--split never)";
      ended = static_cast<int>(Stop::NewGame);
      return;
    }
    games->begin_game(verdict);
    checking = games->newest();
    cycles_seen.clear();
    shows_checked = 0;
  };
  monitor::MonitorClient client(client_options, sink, on_new_game);
  const std::string where = monitor::to_string(*endpoint.endpoint);

  // Ctrl+C (and a plain kill) end the recording, not the process: the file still gets
  // its last shows and the gzip trailer.
  struct sigaction action {}, previous_int{}, previous_term{};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  g_interrupted = 0;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
  auto restore_signals = [&] {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
  };

  if (!client.start()) {
    std::fprintf(stderr, "fieldlens record: %s\n", safe(client.status().last_error).c_str());
    restore_signals();
    log.writer->close();
    return kExitFailure;
  }

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto not_connected_since = Clock::now();
  auto last_progress = Clock::time_point{};
  bool said_waiting = false;
  bool write_failed = false;
  Stop stop = Stop::Interrupted;

  auto progress = [&](bool final_line) {
    const monitor::ClientStatus st = client.status();
    const int cycle = last_cycle.load();
    const std::string game = log.number > 1 ? "game " + std::to_string(log.number) + "  " : "";
    const unsigned long long dropped = st.duplicates + st.late;
    std::fprintf(stderr, "%s%scycle %s  shows %zu  datagrams %llu  bytes %llu%s%s%s", tty ? "\r\033[K" : "",
                 game.c_str(), cycle < 0 ? "-" : std::to_string(cycle).c_str(),
                 log.writer ? log.writer->shows_written() : 0, static_cast<unsigned long long>(st.datagrams),
                 static_cast<unsigned long long>(st.bytes),
                 dropped ? ("  dropped " + std::to_string(dropped)).c_str() : "",
                 final_line ? "" : (st.compression ? "  [zlib]" : ""), final_line || !tty ? "\n" : "");
    std::fflush(stderr);
  };

  for (;;) {
    if (g_interrupted) {
      stop = Stop::Interrupted;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // The network thread moved on to the next game: this one is complete. Close its log
    // and go on with the next game's.
    while (!write_failed && log.number < games->count()) {
      if (!log.finish()) {
        write_failed = true;
        break;
      }
      if (tty) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "%s\n", log.written().c_str());
      const monitor::LiveGame next = games->game(log.number);
      log = GameLog{log.number + 1, monitor::numbered_log_path(o.out, log.number + 1), next.timeline, nullptr};
      std::fprintf(stderr, "new game: %s; recording it to %s\n", printable(next.began_because).c_str(),
                   safe(log.path).c_str());
    }
    if (write_failed || !log.sync()) {
      write_failed = true;
      break;
    }

    if (const int end = ended.load(); end >= 0) {
      stop = static_cast<Stop>(end);
      break;
    }

    const monitor::ClientStatus st = client.status();
    const auto now = Clock::now();
    if (st.state == monitor::ConnectionState::Connected) {
      not_connected_since = now;
      said_waiting = false;
    } else {
      // A server that is there answers within milliseconds: say nothing for that.
      if (!said_waiting && now - not_connected_since > std::chrono::milliseconds(300)) {
        std::fprintf(stderr, "%swaiting for server at %s ...\n", tty ? "\r\033[K" : "",
                     where.c_str());
        said_waiting = true;
      }
      if (o.timeout_s > 0 &&
          now - not_connected_since > std::chrono::duration<double>(o.timeout_s)) {
        stop = Stop::Timeout;
        break;
      }
    }
    if (now - last_progress > std::chrono::milliseconds(tty ? 200 : 2000) &&
        st.state == monitor::ConnectionState::Connected) {
      progress(false);
      last_progress = now;
    }
  }

  client.stop();  // (dispbye)
  restore_signals();
  // (A write error was already said; what was written is closed all the same.)
  const bool finished = log.finish() && !write_failed;
  const bool wrote = log.writer && log.writer->shows_written() > 0;
  if (wrote || stop != Stop::Timeout) progress(true);
  if (!finished) return kExitFailure;
  const monitor::ClientStatus st = client.status();
  switch (stop) {
    case Stop::TimeOver: std::fprintf(stderr, "time_over: "); break;
    case Stop::Cycles: std::fprintf(stderr, "%d cycles: ", o.cycles); break;
    case Stop::Interrupted: std::fprintf(stderr, "interrupted: "); break;
    case Stop::NewGame: std::fprintf(stderr, "%s\n", new_game_stop.c_str()); break;
    case Stop::Timeout:
      std::fprintf(stderr, "fieldlens record: no server answered at %s within %g s (%s)\n",
                   where.c_str(), o.timeout_s,
                   st.last_error.empty() ? "no reply" : safe(st.last_error).c_str());
      if (wrote) std::fprintf(stderr, "%s\n", log.written().c_str());
      return kExitFailure;
  }
  std::fprintf(stderr, "%s\n", log.written().c_str());
  return kExitOk;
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
  cmd->callback([&run, options] { run = [options] { return record(*options); }; });
}

}  // namespace fieldlens::cli
