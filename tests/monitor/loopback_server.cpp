#include "tests/monitor/loopback_server.h"

#include <poll.h>

#include <filesystem>

#include "monitor/monitor_client.h"

namespace monitor::testing {
namespace {

using Clock = std::chrono::steady_clock;

bool is_init_record(const CaptureRecord& r) {
  const std::string_view b = r.bytes;
  return b.starts_with("(server_param ") || b.starts_with("(player_param ") ||
         b.starts_with("(player_type ");
}

constexpr std::size_t kBatch = 64;  // datagrams sent between looks at the sockets

}  // namespace

std::optional<std::string> fixture_path(const std::string& name) {
#ifdef FIELDLENS_FIXTURES_DIR
  const std::filesystem::path path = std::filesystem::path(FIELDLENS_FIXTURES_DIR) / name;
  if (std::filesystem::exists(path)) return path.string();
#endif
  (void)name;
  return std::nullopt;
}

LoopbackServer::LoopbackServer(std::vector<CaptureRecord> records, Options options)
    : records_(std::move(records)), options_(options) {
  for (std::size_t i = 0; i < records_.size(); ++i)
    if (is_init_record(records_[i])) init_records_.push_back(i);
}

LoopbackServer::~LoopbackServer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  if (thread_.joinable()) thread_.join();
}

bool LoopbackServer::start() {
  auto init = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  auto stray = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
  if (!init || !stray) return false;
  init_socket_ = std::move(*init);
  stray_socket_ = std::move(*stray);
  thread_ = std::thread([this] { run(); });
  return true;
}

UdpEndpoint LoopbackServer::init_endpoint() const { return init_socket_.local_endpoint(); }

std::uint16_t LoopbackServer::dedicated_port() const {
  std::lock_guard lock(mutex_);
  return dedicated_ ? dedicated_->local_endpoint().port : 0;
}

std::size_t LoopbackServer::records_sent() const {
  std::lock_guard lock(mutex_);
  return next_;
}

void LoopbackServer::pause_at(std::size_t n) {
  std::lock_guard lock(mutex_);
  pause_at_ = n;
}

void LoopbackServer::resume() {
  std::lock_guard lock(mutex_);
  pause_at_ = SIZE_MAX;
  started_ = Clock::now();
  if (next_ < records_.size()) t_origin_ = records_[next_].t;
}

void LoopbackServer::resume_until(std::size_t n) {
  std::lock_guard lock(mutex_);
  pause_at_ = n;
  started_ = Clock::now();
  if (next_ < records_.size()) t_origin_ = records_[next_].t;
}

void LoopbackServer::restart() {
  std::lock_guard lock(mutex_);
  pause_at_ = SIZE_MAX;
  restarted_ = true;
  client_.reset();
  // The dedicated socket is closed by the network thread (it may be polling it).
}

void LoopbackServer::restart_with(std::vector<CaptureRecord> records) {
  std::lock_guard lock(mutex_);
  records_ = std::move(records);
  init_records_.clear();
  for (std::size_t i = 0; i < records_.size(); ++i)
    if (is_init_record(records_[i])) init_records_.push_back(i);
  next_ = 0;
  replay_init_ = 0;
  pause_at_ = SIZE_MAX;
  restarted_ = true;
  replay_init_on_restart_ = false;
  client_.reset();
}

std::size_t LoopbackServer::record_count() const {
  std::lock_guard lock(mutex_);
  return records_.size();
}

bool LoopbackServer::send_from_foreign_address(const std::string& bytes) {
  std::optional<UdpEndpoint> to;
  {
    std::lock_guard lock(mutex_);
    to = client_;
  }
  if (!to) return false;
  if (!foreign_socket_) foreign_socket_ = UdpSocket::bind(UdpEndpoint{kLoopbackIp + 1, 0});
  return foreign_socket_ && foreign_socket_->send_to(*to, bytes);
}

void LoopbackServer::send_from_init_port(const std::string& bytes) {
  std::optional<UdpEndpoint> to;
  {
    std::lock_guard lock(mutex_);
    to = client_;
  }
  if (to) init_socket_.send_to(*to, bytes);
}

void LoopbackServer::send_from_stray_port(const std::string& bytes) {
  std::optional<UdpEndpoint> to;
  {
    std::lock_guard lock(mutex_);
    to = client_;
  }
  if (to) stray_socket_.send_to(*to, bytes);
}

std::vector<ReceivedCommand> LoopbackServer::received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

bool LoopbackServer::wait_for_received(
    const std::function<bool(const std::vector<ReceivedCommand>&)>& done,
    std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return done(received_); });
}

bool LoopbackServer::wait_for_sent(std::size_t n, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return next_ >= n; });
}

void LoopbackServer::handle(bool on_init_port, const UdpEndpoint& from, std::string bytes) {
  ReceivedCommand command{from, on_init_port, false, std::move(bytes)};
  if (looks_like_zlib(command.text)) {
    if (auto text = inflate_datagram(command.text)) {
      command.compressed = true;
      command.text = std::move(*text);
    }
  }
  const std::string_view text = command.text;
  std::lock_guard lock(mutex_);
  received_.push_back(command);
  changed_.notify_all();
  if (on_init_port) {
    if (client_ && *client_ == from) {
      // What rcssserver does for any datagram from a known monitor on the init port.
      init_socket_.send_to(from, std::string("(error only_init_allowed_on_init_port)\0", 39));
      return;
    }
    if (!text.starts_with("(dispinit")) return;
    if (restarted_ || !dedicated_) {
      dedicated_ = UdpSocket::bind(UdpEndpoint{kLoopbackIp, 0});
      replay_init_ = restarted_ && replay_init_on_restart_ ? init_records_.size() : 0;
      restarted_ = false;
      replay_init_on_restart_ = true;
    }
    client_ = from;
    started_ = Clock::now();
    t_origin_ = next_ < records_.size() ? records_[next_].t : 0;
    return;
  }
  if (text == std::string_view("(dispbye)\0", 10) && client_ && *client_ == from) client_.reset();
}

void LoopbackServer::send_due() {
  std::lock_guard lock(mutex_);
  if (!client_ || !dedicated_) return;
  const auto now = Clock::now();
  for (std::size_t sent = 0; sent < kBatch; ++sent) {
    if (replay_init_ > 0) {
      const auto& r = records_[init_records_[init_records_.size() - replay_init_]];
      dedicated_->send_to(*client_, r.bytes);
      --replay_init_;
      continue;
    }
    if (next_ >= records_.size() || next_ >= pause_at_) break;
    const CaptureRecord& r = records_[next_];
    if (options_.speed > 0) {
      const auto due = started_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>((r.t - t_origin_) /
                                                                    options_.speed));
      if (due > now) break;
    }
    dedicated_->send_to(*client_, r.bytes);
    ++next_;
  }
  changed_.notify_all();
}

void LoopbackServer::run() {
  std::vector<char> buffer(1 << 16);
  for (;;) {
    int timeout_ms = 10;
    int dedicated_fd = -1;
    {
      std::lock_guard lock(mutex_);
      if (stop_) return;
      if (restarted_ && dedicated_ && !client_) dedicated_.reset();
      if (dedicated_) dedicated_fd = dedicated_->fd();
      const bool playing = client_ && dedicated_ &&
                           (replay_init_ > 0 || (next_ < records_.size() && next_ < pause_at_));
      if (playing) timeout_ms = options_.speed > 0 ? 1 : 0;
    }
    pollfd fds[2] = {{init_socket_.fd(), POLLIN, 0}, {dedicated_fd, POLLIN, 0}};
    ::poll(fds, dedicated_fd >= 0 ? 2 : 1, timeout_ms);
    while (auto d = init_socket_.receive(buffer.data(), buffer.size(), std::chrono::milliseconds(0)))
      handle(true, d->from, std::string(buffer.data(), d->size));
    if (dedicated_fd >= 0) {
      for (;;) {
        std::optional<ReceivedDatagram> d;
        {
          std::lock_guard lock(mutex_);
          if (!dedicated_) break;
          d = dedicated_->receive(buffer.data(), buffer.size(), std::chrono::milliseconds(0));
        }
        if (!d) break;
        handle(false, d->from, std::string(buffer.data(), d->size));
      }
    }
    send_due();
  }
}

}  // namespace monitor::testing
