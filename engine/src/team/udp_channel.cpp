#include <libero/udp_channel.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace libero {

UdpChannel::~UdpChannel() { close(); }

void UdpChannel::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool UdpChannel::open(const std::string& bindAddress, std::uint16_t port,
                      const std::string& peerAddress, std::uint16_t peerPort, std::string& error) {
  close();
  in_addr local{}, peer{};
  if (::inet_pton(AF_INET, bindAddress.c_str(), &local) != 1 ||
      ::inet_pton(AF_INET, peerAddress.c_str(), &peer) != 1) {
    error = "not an IPv4 address: '" +
            (::inet_pton(AF_INET, bindAddress.c_str(), &local) != 1 ? bindAddress : peerAddress) +
            "'";
    return false;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return false;
  }
  int on = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr = local;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error = "cannot bind " + bindAddress + ":" + std::to_string(port) + ": " + std::strerror(errno);
    close();
    return false;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  peer_ = peer.s_addr;
  peerPort_ = peerPort;
  return true;
}

bool UdpChannel::send(const std::vector<std::uint8_t>& message) {
  if (fd_ < 0) return false;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(peerPort_);
  to.sin_addr.s_addr = peer_;
  return ::sendto(fd_, message.data(), message.size(), 0, reinterpret_cast<sockaddr*>(&to),
                  sizeof to) == static_cast<ssize_t>(message.size());
}

std::size_t UdpChannel::receive(std::vector<std::vector<std::uint8_t>>& out) {
  std::size_t n = 0;
  if (fd_ < 0) return 0;
  std::uint8_t buf[1500];
  for (;;) {
    ssize_t got = ::recv(fd_, buf, sizeof buf, 0);
    if (got < 0) break;
    out.emplace_back(buf, buf + got);
    ++n;
  }
  return n;
}

}  // namespace libero
