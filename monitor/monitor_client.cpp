#include "monitor/monitor_client.h"

#include "monitor/binary_monitor.h"
#include "monitor/message_decoder.h"
#include "monitor/timeline.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <exception>
#include <mutex>

namespace monitor {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::string with_nul(std::string text) {
  if (text.empty() || text.back() != '\0') text.push_back('\0');
  return text;
}

// "(ok compression N)" -> N
std::optional<int> compression_level_of(const ServerReply& reply) {
  constexpr std::string_view prefix = "(ok compression ";
  if (reply.kind != ServerReply::Kind::Ok || !reply.text.starts_with(prefix)) return std::nullopt;
  int level = 0;
  const char* first = reply.text.data() + prefix.size();
  const auto [end, ec] = std::from_chars(first, reply.text.data() + reply.text.size(), level);
  if (ec != std::errc{}) return std::nullopt;
  return level;
}

// The largest inflated datagram accepted: the server's own limit is 8192 bytes.
constexpr std::size_t kMaxInflated = 1 << 20;
constexpr std::size_t kMaxDatagram = 1 << 16;
constexpr std::size_t kProcessBatch = 32;  // datagrams handled between socket drains

// The first datagrams a server sends a monitor it has just accepted (doc §2): only these
// may move an established connection to a new dedicated port. Anything else from an
// unknown port is a stray, however long the silence.
bool starts_handshake(std::string_view raw) {
  if (const auto mode = binary_mode_of(raw))
    return *mode == DispMode::ServerParams || *mode == DispMode::PlayerParams || *mode == DispMode::PlayerType;
  return raw.starts_with("(server_param ") || raw.starts_with("(player_param ") ||
         raw.starts_with("(player_type ");
}

}  // namespace

std::string_view connection_state_name(ConnectionState state) {
  switch (state) {
    case ConnectionState::Disconnected: return "disconnected";
    case ConnectionState::Connecting: return "connecting";
    case ConnectionState::Connected: return "connected";
    case ConnectionState::Waiting: return "waiting";
  }
  return "?";
}

bool looks_like_zlib(std::string_view d) {
  if (d.size() < 2) return false;
  const auto b0 = static_cast<unsigned char>(d[0]);
  const auto b1 = static_cast<unsigned char>(d[1]);
  return (b0 & 0x0f) == 8 && (b0 >> 4) <= 7 && ((b0 << 8) | b1) % 31 == 0;
}

std::optional<std::string> inflate_datagram(std::string_view datagram) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return std::nullopt;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(datagram.data()));
  z.avail_in = static_cast<uInt>(datagram.size());
  std::string out;
  char chunk[16384];
  bool ok = true;
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    const int rc = inflate(&z, Z_SYNC_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (rc == Z_STREAM_END) break;
    if (rc == Z_BUF_ERROR || (rc == Z_OK && z.avail_in == 0 && z.avail_out != 0)) break;
    if (rc != Z_OK || out.size() > kMaxInflated) {
      ok = false;
      break;
    }
  }
  inflateEnd(&z);
  if (!ok || out.empty()) return std::nullopt;
  return out;
}

std::string deflate_datagram(std::string_view text, int level) {
  z_stream z{};
  deflateInit(&z, std::clamp(level, 0, 9));
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())) + 16, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_SYNC_FLUSH);  // like the server: one stream per datagram, no stream end
  out.resize(out.size() - z.avail_out);
  deflateEnd(&z);
  return out;
}

DatagramSink timeline_sink(std::shared_ptr<Timeline> timeline) {
  return [timeline = std::move(timeline)](std::string_view datagram) -> std::optional<std::string> {
    const DecodeOutcome outcome = apply_datagram(datagram, *timeline);
    if (outcome.kind == DecodeOutcome::Error) return outcome.detail;
    return std::nullopt;
  };
}

struct MonitorClient::Shared {
  mutable std::mutex mutex;
  ClientStatus status;
  std::deque<ServerReply> replies;
  std::deque<std::string> outbox;
  bool stop_requested = false;
  bool running = false;
  UdpSocket socket;
  int wake_fd = -1;

  void wake() const {
    const std::uint64_t one = 1;
    if (wake_fd < 0) return;
    [[maybe_unused]] const auto n = ::write(wake_fd, &one, sizeof one);
  }
  ~Shared() {
    if (wake_fd >= 0) ::close(wake_fd);
  }
};

MonitorClient::MonitorClient(MonitorClientOptions options, DatagramSink sink, NewGameSink on_new_game)
    : options_(options),
      sink_(std::move(sink)),
      on_new_game_(std::move(on_new_game)),
      shared_(std::make_shared<Shared>()) {
  shared_->status.server = options_.server;
}

MonitorClient::~MonitorClient() { stop(); }

bool MonitorClient::start() {
  std::lock_guard lock(shared_->mutex);
  if (shared_->running) return true;
  std::string error;
  auto socket = UdpSocket::bind(UdpEndpoint{0, 0}, &error);
  if (!socket) {
    shared_->status.last_error = "cannot open the monitor socket: " + error;
    return false;
  }
  shared_->status.receive_buffer_bytes = socket->set_receive_buffer(options_.receive_buffer_bytes);
  if (shared_->wake_fd < 0) shared_->wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  shared_->socket = std::move(*socket);
  shared_->stop_requested = false;
  shared_->running = true;
  shared_->status.state = ConnectionState::Connecting;
  thread_ = std::thread([this] { run(); });
  return true;
}

void MonitorClient::stop() {
  {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->running) return;
    shared_->stop_requested = true;
  }
  shared_->wake();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(shared_->mutex);
  shared_->running = false;
  shared_->status.state = ConnectionState::Disconnected;
}

bool MonitorClient::send(std::string command) {
  {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->running || shared_->stop_requested) return false;
    shared_->outbox.push_back(with_nul(std::move(command)));
  }
  shared_->wake();
  return true;
}

ClientStatus MonitorClient::status() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->status;
}

std::vector<ServerReply> MonitorClient::take_replies() {
  std::lock_guard lock(shared_->mutex);
  std::vector<ServerReply> out(shared_->replies.begin(), shared_->replies.end());
  shared_->replies.clear();
  return out;
}

void MonitorClient::run() {
  Shared& sh = *shared_;
  UdpSocket& socket = sh.socket;
  const UdpEndpoint server = options_.server;

  // Everything below belongs to this thread; `st` is published to sh.status each turn.
  ClientStatus st;
  {
    std::lock_guard lock(sh.mutex);
    st = sh.status;
  }
  bool awaiting_reply = false;  // a dispinit went out and nothing has come back yet
  bool refused = false;         // illegal_client_version: retrying cannot help
  bool gave_up = false;         // silent, and options_.reconnect is off
  bool compress_out = false;
  auto retry = options_.retry_initial;
  Clock::time_point dispinit_sent{}, next_retry{}, last_rx{}, last_show{};
  std::optional<Clock::time_point> command_sent_at;
  std::vector<ServerReply> new_replies;
  GameBoundary games;
  auto new_game = [&](const GameVerdict& verdict) {
    ++st.games;
    if (on_new_game_) {
      try {
        on_new_game_(verdict);
      } catch (const std::exception& e) {  // like a throwing sink: keep the thread
        st.last_error = std::string("new-game callback threw: ") + e.what();
      }
    }
  };

  // Commands to the dedicated port are compressed once the server compresses; the init
  // port only ever reads plain text.
  auto send_text = [&](const UdpEndpoint& to, const std::string& wire, bool may_compress) {
    std::string error;
    const std::string bytes = compress_out && may_compress ? deflate_datagram(wire) : wire;
    if (!socket.send_to(to, bytes, &error)) st.last_error = error;
  };
  auto send_dispinit = [&] {
    send_text(server, with_nul(format_dispinit(options_.version)), false);
    dispinit_sent = Clock::now();
    awaiting_reply = true;
    next_retry = dispinit_sent + retry;
    retry = std::min(retry * 2, options_.retry_max);
  };

  auto accept = [&](std::string_view raw, Clock::time_point at) {
    ++st.datagrams;
    st.bytes += raw.size();
    last_rx = at;
    awaiting_reply = false;
    retry = options_.retry_initial;
    if (!refused) st.state = ConnectionState::Connected;

    std::optional<std::string> inflated;
    if (looks_like_zlib(raw)) {
      inflated = inflate_datagram(raw);
      if (!inflated) {
        ++st.sink_errors;
        st.last_error = "datagram " + std::to_string(st.datagrams) + " (" +
                        std::to_string(raw.size()) + " bytes) looks like zlib but does not inflate";
        return;
      }
      st.compression = true;
    }
    const std::string_view text = inflated ? std::string_view(*inflated) : raw;

    const auto binary_mode = binary_mode_of(text);  // v1 / v2 monitors
    if (text.starts_with("(show ") || binary_mode == DispMode::Show) {
      if (const auto facts = show_facts(text)) {
        const GameVerdict verdict = games.on_show(*facts);
        if (verdict.kind == GameVerdict::Duplicate) {
          ++st.duplicates;
          return;
        }
        if (verdict.kind == GameVerdict::Late) {
          ++st.late;
          return;
        }
        if (verdict.new_game()) new_game(verdict);
        else if (st.games == 0) st.games = 1;
      }
      if (last_show != Clock::time_point{}) {
        const double interval = ms_between(last_show, at);
        st.interval_ms = st.interval_ms == 0 ? interval : 0.9 * st.interval_ms + 0.1 * interval;
        st.jitter_ms = 0.9 * st.jitter_ms + 0.1 * std::abs(interval - st.interval_ms);
      }
      last_show = at;
    } else if (auto reply = parse_server_reply(binary_mode ? binary_msg_text(text).value_or("") : text)) {
      // (A binary msg carries no time, so its reply has no cycle, like a bare one.)
      if (command_sent_at && ms_between(*command_sent_at, at) <= 1000.0)
        st.reply_rtt_ms = ms_between(*command_sent_at, at);
      command_sent_at.reset();
      if (const auto level = compression_level_of(*reply)) {
        compress_out = *level >= 0;
        st.compression = compress_out;
      }
      if (reply->kind == ServerReply::Kind::Error) st.last_error = "server: " + reply->text;
      new_replies.push_back(std::move(*reply));
    }
    if (sink_) {
      std::optional<std::string> error;
      try {
        error = sink_(text);
      } catch (const std::exception& e) {  // a throwing sink must not end the thread
        error = std::string("sink threw: ") + e.what();
      }
      if (error) {
        ++st.sink_errors;
        st.last_error = "datagram " + std::to_string(st.datagrams) + ": " + *error;
      }
    }
  };

  auto handle = [&](const UdpEndpoint& from, std::string_view raw, Clock::time_point at) {
    if (from.ip != server.ip || gave_up) {
      ++st.ignored;
      return;
    }
    if (from.port == server.port) {
      // The init port answers only init errors (bare, uncompressed).
      if (auto reply = parse_server_reply(raw)) {  // a reply, not part of the stream
        st.last_error = "server init port: " + reply->text;
        if (reply->text == "(error illegal_client_version)") {
          refused = true;
          awaiting_reply = false;
          st.state = ConnectionState::Disconnected;
        } else if (reply->text == "(error only_init_allowed_on_init_port)" && st.dedicated) {
          awaiting_reply = false;  // the server still knows us: keep the dedicated port
        }
        // Without a dedicated port yet, this error answers a re-sent dispinit that crossed
        // the reply to an earlier one: that reply is still on its way, keep waiting for it.
        new_replies.push_back(std::move(*reply));
        return;  // nothing for the timeline in an init error
      }
      accept(raw, at);  // a version-1 monitor is served from the init port itself
      return;
    }
    // The first reply names the dedicated port. Once there is one, only a handshake (a
    // restarted server's server_param; its port may even be the old one again) may name
    // another: the same server carrying on after a silence sends no server_param.
    const bool same_port = st.dedicated && from.port == st.dedicated->port;
    if (awaiting_reply && !refused && (!st.dedicated || starts_handshake(raw))) {
      st.dedicated = from;
      ++st.connects;
      st.handshake_rtt_ms = ms_between(dispinit_sent, at);
      st.compression = false;  // a fresh (or restarted) server talks plain text
      compress_out = false;
      if (const GameVerdict verdict = games.on_handshake(); verdict.new_game()) new_game(verdict);
      accept(raw, at);
      return;
    }
    if (same_port) {
      accept(raw, at);
      return;
    }
    ++st.ignored;
  };

  struct Pending {
    UdpEndpoint from;
    std::string bytes;
    Clock::time_point at;
  };
  std::deque<Pending> pending;
  std::vector<char> buffer(kMaxDatagram);
  auto drain = [&] {
    while (auto d = socket.receive(buffer.data(), buffer.size(), std::chrono::milliseconds(0))) {
      if (d->truncated) {
        ++st.sink_errors;
        st.last_error = "datagram over " + std::to_string(kMaxDatagram) + " bytes dropped";
        continue;
      }
      pending.push_back(Pending{d->from, std::string(buffer.data(), d->size), Clock::now()});
    }
  };

  send_dispinit();
  for (;;) {
    std::deque<std::string> outbox;
    bool stopping = false;
    {
      std::lock_guard lock(sh.mutex);
      stopping = sh.stop_requested;
      if (st.dedicated) outbox.swap(sh.outbox);
    }
    for (const std::string& command : outbox) {  // what was queued goes out before dispbye
      send_text(*st.dedicated, command, true);
      ++st.commands_sent;
      command_sent_at = Clock::now();
    }
    if (stopping) break;

    // Sleep until a datagram, a command, or the next timer.
    const auto now = Clock::now();
    Clock::time_point deadline = now + std::chrono::milliseconds(100);
    if (st.state == ConnectionState::Connected)
      deadline = std::min(deadline, last_rx + options_.silence_threshold);
    else if (!refused && !gave_up)
      deadline = std::min(deadline, next_retry);
    const int timeout_ms =
        pending.empty()
            ? static_cast<int>(std::max<long long>(
                  0, std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count()))
            : 0;
    pollfd fds[2] = {{socket.fd(), POLLIN, 0}, {sh.wake_fd, POLLIN, 0}};
    ::poll(fds, sh.wake_fd >= 0 ? 2 : 1, timeout_ms);
    if (fds[1].revents & POLLIN) {
      std::uint64_t count = 0;
      [[maybe_unused]] auto n = ::read(sh.wake_fd, &count, sizeof count);
    }

    // Drain first, then decode a few, so that the kernel buffer stays nearly empty
    // through a burst.
    drain();
    for (std::size_t i = 0; i < kProcessBatch && !pending.empty(); ++i) {
      handle(pending.front().from, pending.front().bytes, pending.front().at);
      pending.pop_front();
      if (i % 8 == 7) drain();
    }

    const auto later = Clock::now();
    if (pending.empty() && st.state == ConnectionState::Connected &&
        later - last_rx >= options_.silence_threshold) {
      if (options_.reconnect) {
        st.state = ConnectionState::Waiting;
        retry = options_.retry_initial;
        send_dispinit();
      } else {
        gave_up = true;
        st.state = ConnectionState::Disconnected;
        st.last_error = "the server went silent (auto-reconnect is off)";
      }
    } else if (!refused && !gave_up && pending.empty() &&
               (st.state == ConnectionState::Connecting || st.state == ConnectionState::Waiting) &&
               later >= next_retry) {
      send_dispinit();
    }

    std::lock_guard lock(sh.mutex);
    sh.status = st;
    for (auto& r : new_replies) sh.replies.push_back(std::move(r));
    new_replies.clear();
  }

  if (st.dedicated && !refused && !gave_up) send_text(*st.dedicated, with_nul(format_dispbye()), true);
  st.state = ConnectionState::Disconnected;
  std::lock_guard lock(sh.mutex);
  sh.status = st;
  for (auto& r : new_replies) sh.replies.push_back(std::move(r));
}

}  // namespace monitor
