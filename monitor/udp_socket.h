#pragma once
// A small RAII IPv4 UDP socket for talking to rcssserver: bind, send to an address,
// poll-receive with the sender's address, and a receive buffer sized for bursts.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace monitor {

struct UdpEndpoint {
  std::uint32_t ip = 0;    // host byte order, 127.0.0.1 = 0x7f000001
  std::uint16_t port = 0;  // host byte order
  bool operator==(const UdpEndpoint&) const = default;
};
std::string to_string(const UdpEndpoint& endpoint);  // "127.0.0.1:6000"

// "HOST" or "HOST:PORT" (HOST a dotted IPv4 address or a name that resolves to one).
// Errors name what was wrong: "bad port '70000' in '...'", "cannot resolve host 'x'".
struct EndpointParse {
  std::optional<UdpEndpoint> endpoint;
  std::string error;
};
EndpointParse parse_endpoint(std::string_view host_port, std::uint16_t default_port);

struct ReceivedDatagram {
  UdpEndpoint from;
  std::size_t size = 0;  // bytes written into the caller's buffer
  bool truncated = false;
};

class UdpSocket {
 public:
  UdpSocket() = default;  // not open
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Opens a socket bound to local (port 0 = ephemeral). Empty optional + error on failure.
  static std::optional<UdpSocket> bind(UdpEndpoint local, std::string* error = nullptr);

  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  UdpEndpoint local_endpoint() const;

  // Asks for `bytes` of kernel receive buffer (SO_RCVBUFFORCE where permitted, else
  // SO_RCVBUF, which the kernel caps at net.core.rmem_max) and returns what it granted.
  int set_receive_buffer(int bytes);
  int receive_buffer() const;

  // True when the whole datagram went out.
  bool send_to(const UdpEndpoint& to, std::string_view bytes, std::string* error = nullptr);

  // Waits up to `timeout` (0 = just look) for a datagram; nullopt when none came.
  std::optional<ReceivedDatagram> receive(char* buffer, std::size_t capacity,
                                          std::chrono::milliseconds timeout);

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  void close();
  int fd_ = -1;
};

inline constexpr std::uint32_t kLoopbackIp = 0x7f000001;

}  // namespace monitor
