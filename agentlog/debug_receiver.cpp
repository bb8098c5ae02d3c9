#include "agentlog/debug_receiver.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace agentlog {
namespace {
// The most one IPv4 UDP datagram can hold (65,507) fits: nothing is ever cut by the read.
constexpr std::size_t kBufferBytes = 64 * 1024;
// How long the thread waits for a datagram before it looks at the stop flag again.
constexpr std::chrono::milliseconds kPollWait{20};
}  // namespace

std::string debug_port_error(const monitor::UdpEndpoint& bind, const std::string& socket_error) {
  std::string text = "--debug-port " + std::to_string(bind.port) + ": cannot listen on " + monitor::to_string(bind) +
                     " (" + socket_error + ")";
  if (socket_error.find(std::strerror(EADDRINUSE)) != std::string::npos)
    text += "; another debug server (soccerwindow2?) has the port";
  return text + ": choose another with --debug-port PORT, or --debug-port 0 to listen to none";
}

DebugReceiver::DebugReceiver(DebugReceiverOptions options, std::shared_ptr<LiveDebugStore> store,
                             DebugDatagramTap tap)
    : options_(std::move(options)), store_(std::move(store)), tap_(std::move(tap)) {}

DebugReceiver::~DebugReceiver() { stop(); }

bool DebugReceiver::start(std::string& error) {
  if (thread_.joinable()) return true;
  std::string socket_error;
  std::optional<monitor::UdpSocket> socket = monitor::UdpSocket::bind(options_.bind, &socket_error);
  if (!socket) {
    error = debug_port_error(options_.bind, socket_error);
    return false;
  }
  socket_ = std::move(*socket);
  local_ = socket_.local_endpoint();
  receive_buffer_ = socket_.set_receive_buffer(options_.receive_buffer_bytes);
  stop_ = false;
  thread_ = std::thread([this] { run(); });
  return true;
}

void DebugReceiver::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  socket_ = monitor::UdpSocket();  // the port is free again (a later start() can bind it)
}

void DebugReceiver::run() {
  std::string buffer(kBufferBytes, '\0');
  while (!stop_) {
    // Wait for one, then drain whatever else is queued before looking at the flag again.
    auto wait = kPollWait;
    while (const auto got = socket_.receive(buffer.data(), buffer.size(), wait)) {
      wait = std::chrono::milliseconds(0);
      take(got->from, std::string_view(buffer.data(), got->size));
    }
  }
  // What arrived before stop() is still read: a recording keeps every datagram sent until then.
  while (const auto got = socket_.receive(buffer.data(), buffer.size(), std::chrono::milliseconds(0)))
    take(got->from, std::string_view(buffer.data(), got->size));
}

void DebugReceiver::take(const monitor::UdpEndpoint& from, std::string_view datagram) {
  if (std::find(options_.allowed.begin(), options_.allowed.end(), from.ip) == options_.allowed.end()) {
    store_->add_foreign();
  } else {
    if (tap_) tap_(datagram);
    store_->add(datagram);
  }
  datagrams_.fetch_add(1);  // after the store: datagrams() >= n means n are in the store's counts
}

}  // namespace agentlog
