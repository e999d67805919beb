#include <sim2d/team_channel.hpp>

#include "random.hpp"

namespace libero::sim2d {

TeamChannel::TeamChannel(const TeamChannelConfig& config, std::array<int, 2> teamSize,
                         std::uint64_t seed)
    : config_(config),
      teamSize_(teamSize),
      rng_(seed),
      inbox_(static_cast<std::size_t>(teamSize[0] + teamSize[1])) {}

bool TeamChannel::send(int team, int robot, const std::vector<std::uint8_t>& bytes, double now) {
  if (static_cast<int>(bytes.size()) > config_.maxBytes) return false;
  ++sent_;
  for (int to = 0; to < teamSize_[team]; ++to) {
    if (to == robot) continue;
    // Loss per recipient: a broadcast reaches some teammates and not others.
    if (detail::chance(rng_, config_.loss)) {
      ++dropped_;
      continue;
    }
    queue_.push_back(Pending{now + config_.delay, team, to, TeamMessage{robot, now, bytes}});
  }
  return true;
}

void TeamChannel::deliver(double now) {
  for (auto& box : inbox_) box.clear();
  // 1e-9: due times and the clock are both sums of floating-point steps.
  while (!queue_.empty() && queue_.front().due <= now + 1e-9) {
    Pending& p = queue_.front();
    const std::size_t i = static_cast<std::size_t>(p.team == 0 ? p.to : teamSize_[0] + p.to);
    inbox_[i].push_back(std::move(p.message));
    queue_.pop_front();
  }
}

const std::vector<TeamMessage>& TeamChannel::inbox(int team, int robot) const {
  return inbox_[static_cast<std::size_t>(team == 0 ? robot : teamSize_[0] + robot)];
}

}  // namespace libero::sim2d
