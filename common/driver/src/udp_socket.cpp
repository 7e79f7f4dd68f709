#include "teleop/driver/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace teleop::driver {

sockaddr_in UdpSocket::address(const std::string& host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error("'" + host + "' is not an IPv4 address (expected e.g. 127.0.0.1)");
  return a;
}

UdpSocket::UdpSocket(const std::string& host, std::uint16_t port) {
  const sockaddr_in a = address(host, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("cannot create a UDP socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + host + ":" + std::to_string(port) + ": " + why);
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::sendTo(const std::uint8_t* data, std::size_t size, const sockaddr_in& to) {
  return ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) ==
         static_cast<ssize_t>(size);
}

long UdpSocket::receive(std::uint8_t* data, std::size_t capacity, sockaddr_in& from) {
  socklen_t length = sizeof from;
  // MSG_TRUNC: the datagram's real size, so that an oversized one is seen as such.
  const ssize_t n = ::recvfrom(fd_, data, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&from), &length);
  if (n < 0) return -1;
  return n > static_cast<ssize_t>(capacity) ? static_cast<long>(capacity) + 1 : static_cast<long>(n);
}

bool UdpSocket::waitReadable(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

std::uint16_t UdpSocket::port() const {
  sockaddr_in a{};
  socklen_t length = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &length);
  return ntohs(a.sin_port);
}

}  // namespace teleop::driver
