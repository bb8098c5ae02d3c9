#include "monitor/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace monitor {
namespace {

sockaddr_in to_sockaddr(const UdpEndpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.ip);
  a.sin_port = htons(e.port);
  return a;
}

UdpEndpoint from_sockaddr(const sockaddr_in& a) {
  return UdpEndpoint{ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

void set_error(std::string* error, std::string text) {
  if (error) *error = std::move(text);
}

}  // namespace

std::string to_string(const UdpEndpoint& e) {
  return std::to_string((e.ip >> 24) & 0xff) + "." + std::to_string((e.ip >> 16) & 0xff) + "." +
         std::to_string((e.ip >> 8) & 0xff) + "." + std::to_string(e.ip & 0xff) + ":" +
         std::to_string(e.port);
}

EndpointParse parse_endpoint(std::string_view text, std::uint16_t default_port) {
  EndpointParse out;
  std::string_view host = text;
  std::uint16_t port = default_port;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    host = text.substr(0, colon);
    const std::string_view port_text = text.substr(colon + 1);
    unsigned value = 0;
    const auto [end, ec] =
        std::from_chars(port_text.data(), port_text.data() + port_text.size(), value);
    if (port_text.empty() || ec != std::errc{} || end != port_text.data() + port_text.size() ||
        value == 0 || value > 65535) {
      out.error = "bad port '" + std::string(port_text) + "' in '" + std::string(text) +
                  "' (expected 1..65535)";
      return out;
    }
    port = static_cast<std::uint16_t>(value);
  }
  if (host.empty()) {
    out.error = "no host in '" + std::string(text) + "'";
    return out;
  }
  const std::string host_str(host);
  in_addr addr{};
  if (inet_pton(AF_INET, host_str.c_str(), &addr) == 1) {
    out.endpoint = UdpEndpoint{ntohl(addr.s_addr), port};
    return out;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host_str.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
    out.error = "cannot resolve host '" + host_str + "'";
    return out;
  }
  const auto* sin = reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  out.endpoint = UdpEndpoint{ntohl(sin->sin_addr.s_addr), port};
  freeaddrinfo(found);
  return out;
}

UdpSocket::~UdpSocket() { close(); }

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

void UdpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::optional<UdpSocket> UdpSocket::bind(UdpEndpoint local, std::string* error) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    set_error(error, std::string("socket(): ") + std::strerror(errno));
    return std::nullopt;
  }
  UdpSocket socket(fd);
  const sockaddr_in a = to_sockaddr(local);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    set_error(error, "bind(" + to_string(local) + "): " + std::strerror(errno));
    return std::nullopt;
  }
  return socket;
}

UdpEndpoint UdpSocket::local_endpoint() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return {};
  return from_sockaddr(a);
}

int UdpSocket::set_receive_buffer(int bytes) {
  // The kernel doubles the value it stores (bookkeeping overhead); FORCE needs
  // CAP_NET_ADMIN and is allowed to pass rmem_max.
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof bytes) != 0)
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  return receive_buffer();
}

int UdpSocket::receive_buffer() const {
  int value = 0;
  socklen_t len = sizeof value;
  if (::getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &value, &len) != 0) return 0;
  return value;
}

bool UdpSocket::send_to(const UdpEndpoint& to, std::string_view bytes, std::string* error) {
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t sent = ::sendto(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL,
                                reinterpret_cast<const sockaddr*>(&a), sizeof a);
  if (sent == static_cast<ssize_t>(bytes.size())) return true;
  set_error(error, "sendto(" + to_string(to) + "): " +
                       (sent < 0 ? std::strerror(errno) : std::string("short write")));
  return false;
}

std::optional<ReceivedDatagram> UdpSocket::receive(char* buffer, std::size_t capacity,
                                                   std::chrono::milliseconds timeout) {
  if (fd_ < 0) return std::nullopt;
  if (timeout.count() > 0) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (ready <= 0) return std::nullopt;
  }
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return std::nullopt;  // EAGAIN, or an ICMP error surfaced: nothing to read
  ReceivedDatagram d;
  d.from = from_sockaddr(from);
  d.truncated = static_cast<std::size_t>(n) > capacity;
  d.size = d.truncated ? capacity : static_cast<std::size_t>(n);
  return d;
}

}  // namespace monitor
