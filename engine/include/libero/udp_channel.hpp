#pragma once
// Team messages over UDP on a real robot (docs/team.md): one non-blocking socket bound to a
// port; `send` goes to a broadcast or unicast address, `receive` drains what arrived. The
// bytes are the same team messages as in simulation (encodeTeamMessage / TeamInbox).
#include <cstdint>
#include <string>
#include <vector>

namespace libero {

class UdpChannel {
 public:
  UdpChannel() = default;
  ~UdpChannel();
  UdpChannel(const UdpChannel&) = delete;
  UdpChannel& operator=(const UdpChannel&) = delete;

  // Binds `bindAddress:port` (e.g. "0.0.0.0" on a robot, "127.0.0.1" in tests) and sends to
  // `peerAddress:peerPort` (a broadcast address such as "10.0.255.255" enables SO_BROADCAST).
  // False with `error` set.
  bool open(const std::string& bindAddress, std::uint16_t port, const std::string& peerAddress,
            std::uint16_t peerPort, std::string& error);
  void close();
  bool send(const std::vector<std::uint8_t>& message);
  // Appends every datagram that arrived since the last call to `out` (never blocks).
  std::size_t receive(std::vector<std::vector<std::uint8_t>>& out);
  std::uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::uint32_t peer_ = 0;  // network order
  std::uint16_t peerPort_ = 0;
};

}  // namespace libero
