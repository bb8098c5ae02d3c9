// `fieldlens record`: a headless monitor that records a live game to a v6 .rcg[.gz]
// until time_over, N cycles, Ctrl+C or --timeout, closing the file properly in every case.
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
#include "monitor/monitor_client.h"
#include "monitor/rcg_writer.h"
#include "monitor/timeline.h"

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
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Why recording stopped.
enum class Stop { TimeOver, Cycles, Interrupted, Timeout };

int record(const RecordOptions& o) {
  using Clock = std::chrono::steady_clock;
  const monitor::EndpointParse endpoint = monitor::parse_endpoint(o.connect, 6000);
  if (!endpoint.endpoint) {
    std::fprintf(stderr, "fieldlens record: --connect: %s\n", endpoint.error.c_str());
    return kExitBadUsage;
  }
  if (o.out.empty()) {
    std::fprintf(stderr, "fieldlens record: --out FILE.rcg[.gz] is required\n");
    return kExitBadUsage;
  }
  if (o.cycles < 0 || o.timeout_s < 0) {
    std::fprintf(stderr, "fieldlens record: --cycles and --timeout must not be negative\n");
    return kExitBadUsage;
  }

  monitor::RcgWriter writer;
  if (!writer.open(o.out, ends_with(o.out, ".gz"))) {
    std::fprintf(stderr, "fieldlens record: cannot write '%s': %s\n", o.out.c_str(),
                 writer.error().c_str());
    return kExitFailure;
  }

  auto timeline = std::make_shared<monitor::Timeline>();
  monitor::MonitorClientOptions client_options;
  client_options.server = *endpoint.endpoint;
  client_options.version = o.version;
  // The end (time_over, N cycles) is judged on the network thread as each show lands,
  // so that nothing after it reaches the timeline and the log ends exactly there.
  std::atomic<int> ended{-1};  // a Stop once decided
  std::set<int> cycles_seen;   // network thread only
  std::size_t shows_checked = 0;
  int last_cycle_seen = -1;
  std::atomic<int> last_cycle{-1};
  auto apply = monitor::timeline_sink(timeline);
  auto sink = [&, apply](std::string_view datagram) -> std::optional<std::string> {
    if (ended.load() >= 0) return std::nullopt;
    auto error = apply(datagram);
    for (const std::size_t n = timeline->size(); shows_checked < n; ++shows_checked) {
      const model::WorldState w = timeline->world(shows_checked);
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
  monitor::MonitorClient client(client_options, sink);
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
    std::fprintf(stderr, "fieldlens record: %s\n", client.status().last_error.c_str());
    restore_signals();
    writer.close();
    return kExitFailure;
  }

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto not_connected_since = Clock::now();
  auto last_progress = Clock::time_point{};
  bool said_waiting = false;
  Stop stop = Stop::Interrupted;

  auto progress = [&](bool final_line) {
    const monitor::ClientStatus st = client.status();
    const int cycle = last_cycle.load();
    std::fprintf(stderr, "%scycle %s  shows %zu  datagrams %llu  bytes %llu%s%s",
                 tty ? "\r\033[K" : "", cycle < 0 ? "-" : std::to_string(cycle).c_str(),
                 writer.shows_written(), static_cast<unsigned long long>(st.datagrams),
                 static_cast<unsigned long long>(st.bytes),
                 final_line ? "" : (st.compression ? "  [zlib]" : ""),
                 final_line || !tty ? "\n" : "");
    std::fflush(stderr);
  };

  for (;;) {
    if (g_interrupted) {
      stop = Stop::Interrupted;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    // Nothing goes to the file before the first show, so a run that never reaches a game
    // (no server, wrong port) leaves no header-only log behind.
    if (!timeline->empty() && !writer.sync(*timeline)) break;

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
  const bool synced = timeline->empty() || writer.sync(*timeline);
  const bool closed = writer.close();
  if (writer.shows_written() > 0 || stop != Stop::Timeout) progress(true);
  if (!synced || !closed) {
    std::fprintf(stderr, "fieldlens record: writing '%s' failed: %s\n", o.out.c_str(),
                 writer.error().c_str());
    return kExitFailure;
  }
  const monitor::ClientStatus st = client.status();
  switch (stop) {
    case Stop::TimeOver: std::fprintf(stderr, "time_over: "); break;
    case Stop::Cycles: std::fprintf(stderr, "%d cycles: ", o.cycles); break;
    case Stop::Interrupted: std::fprintf(stderr, "interrupted: "); break;
    case Stop::Timeout:
      std::fprintf(stderr, "fieldlens record: no server answered at %s within %g s (%s)\n",
                   where.c_str(), o.timeout_s,
                   st.last_error.empty() ? "no reply" : st.last_error.c_str());
      return kExitFailure;
  }
  std::fprintf(stderr, "wrote %zu shows to %s\n", writer.shows_written(), o.out.c_str());
  return kExitOk;
}

}  // namespace

void add_record_command(CLI::App& root, CommandRunner& run) {
  auto options = std::make_shared<RecordOptions>();
  CLI::App* cmd = root.add_subcommand(
      "record", "Record a live game from rcssserver to a v6 game log (.rcg or .rcg.gz)");
  cmd->add_option("--connect", options->connect, "Server as HOST[:PORT] (port defaults to 6000)")
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Log to write; gzip when it ends in .gz")->required();
  cmd->add_option("--cycles", options->cycles, "Stop after N cycles (default: until time_over)");
  cmd->add_option("--timeout", options->timeout_s,
                  "Give up (exit 1) when no server answers for S seconds (default: keep trying)");
  cmd->add_option("--version", options->version, "Monitor protocol version (1, 2: binary; 3, 4 or 5: text)")
      ->check(CLI::Range(1, 5))
      ->capture_default_str();
  cmd->callback([&run, options] { run = [options] { return record(*options); }; });
}

}  // namespace fieldlens::cli
