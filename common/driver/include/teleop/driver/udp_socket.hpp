#pragma once
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace teleop::driver {

/// A non-blocking IPv4 UDP socket for the wire protocol: bound at construction, datagrams sent to
/// an address and received with theirs. Throws std::runtime_error with the address at set-up;
/// sendTo / receive return status values (per cycle, no allocation).
class UdpSocket {
 public:
  /// Binds to host:port (port 0: any free port).
  UdpSocket(const std::string& host, std::uint16_t port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// The IPv4 address of host:port; throws std::runtime_error for one that is not an IPv4 address.
  static sockaddr_in address(const std::string& host, std::uint16_t port);

  bool sendTo(const std::uint8_t* data, std::size_t size, const sockaddr_in& to);
  /// One waiting datagram into `data` (up to `capacity` bytes): its size, or -1 when none waits.
  /// A datagram longer than capacity is cut (its size then says capacity + 1: refuse it).
  long receive(std::uint8_t* data, std::size_t capacity, sockaddr_in& from);
  /// Waits up to timeout_ms for a datagram to read (true) or none came (false).
  bool waitReadable(int timeout_ms);
  std::uint16_t port() const;

 private:
  int fd_ = -1;
};

}  // namespace teleop::driver
