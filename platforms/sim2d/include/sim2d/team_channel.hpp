#pragma once
// Team messages: robots of one team exchange opaque byte strings through a lossy channel
// with a fixed delay, like the SPL's WiFi broadcast.
#include <sim2d/config.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

namespace libero::sim2d {

struct TeamMessage {
  int from = 0;       // sender's number in the team
  double sentAt = 0;  // sim time of send()
  std::vector<std::uint8_t> bytes;
};

class TeamChannel {
 public:
  TeamChannel(const TeamChannelConfig& config, std::array<int, 2> teamSize, std::uint64_t seed);

  // Queues a message for every teammate of (team, robot). Loss is drawn per recipient at
  // send time. Returns false (and queues nothing) if the message exceeds maxBytes.
  bool send(int team, int robot, const std::vector<std::uint8_t>& bytes, double now);

  // Called once per step with the new sim time: the messages delivered in the previous step
  // are dropped, those due by `now` land in the inboxes.
  void deliver(double now);

  // The messages that arrived during the last step, in sending order.
  const std::vector<TeamMessage>& inbox(int team, int robot) const;

  std::uint64_t sent() const { return sent_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  struct Pending {
    double due;
    int team, to;
    TeamMessage message;
  };
  TeamChannelConfig config_;
  std::array<int, 2> teamSize_;
  std::mt19937_64 rng_;
  std::deque<Pending> queue_;  // the delay is constant, so sending order is delivery order
  std::vector<std::vector<TeamMessage>> inbox_;  // team 0 robots first
  std::uint64_t sent_ = 0, dropped_ = 0;
};

}  // namespace libero::sim2d
