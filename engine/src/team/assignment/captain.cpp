// `captain` (after NUbots): one robot, the captain (the robot playing the `captain` role,
// goalkeeper by default), assigns roles to the others in its team message. The fastest to the
// ball chases; the others are sent to field areas by distance: two attackers and one defender
// when the chaser is in the opponent half, one attacker and two defenders in the own half.
// A robot that hears no captain keeps its role.
#include "team/assignment/options.hpp"

#include <algorithm>

namespace libero {
namespace {

class CaptainRule final : public AssignmentRule {
 public:
  CaptainRule(const TeamDef& team, int number, Diagnostics& diag) : team_(team), number_(number) {
    assignment::Options o(team, diag, {"captain", "chaser", "attacker", "defender"});
    captain_ = o.role("captain", "goalkeeper");
    chaser_ = o.role("chaser", "striker");
    attacker_ = o.role("attacker", "attacker");
    defender_ = o.role("defender", "defender");
  }

  std::string decide(const AssignmentInput& in) override {
    const double now = in.world.time;
    orders_.fill(kNoRole);
    if (in.role == captain_) {
      command(in);
      return in.role;
    }
    for (const auto& r : in.world.teammates) {
      const TeamInbox::Entry* e = in.inbox.fresh(r.number, now);
      if (!e || r.role != captain_) continue;
      std::uint8_t id = e->message.assigned[static_cast<std::size_t>(number_ - 1)];
      const auto names = roleNames(team_);
      if (id < names.size()) return names[id];
    }
    return in.role;
  }

  void intention(TeamIntention& out) override { out.assigned = orders_; }

 private:
  struct Player {
    int number;
    Pose2 pose;
    double timeToBall;
  };

  void command(const AssignmentInput& in) {
    std::vector<Player> players;
    for (const auto& r : in.world.teammates) {
      const TeamInbox::Entry* e = in.inbox.fresh(r.number, in.world.time);
      if (e && !e->message.penalized && r.role != captain_)
        players.push_back({r.number, r.pose, r.timeToBall});
    }
    Vec2 ball;
    if (players.empty() || !assignment::bestBall(in.world, ball)) return;
    auto chaser = std::min_element(
        players.begin(), players.end(),
        [](const Player& a, const Player& b) { return a.timeToBall < b.timeToBall; });
    order(chaser->number, chaser_);
    players.erase(chaser);
    const bool attacking = ball.x() > 0;
    const double half = in.world.fieldLength / 2;
    // Areas in the order they are filled; each takes the nearest robot still free.
    struct Spot {
      Vec2 at;
      const std::string* role;
    };
    std::vector<Spot> spots;
    const Vec2 attack{std::min(ball.x() + 0.5, half - 1.0), 0}, defend{-half / 2, 0};
    if (attacking)
      spots = {{attack + Vec2(0, 1.5), &attacker_},
               {attack - Vec2(0, 1.5), &attacker_},
               {defend, &defender_}};
    else
      spots = {{defend + Vec2(0, 1.2), &defender_},
               {defend - Vec2(0, 1.2), &defender_},
               {attack, &attacker_}};
    for (const Spot& s : spots) {
      if (players.empty()) break;
      auto near =
          std::min_element(players.begin(), players.end(), [&](const Player& a, const Player& b) {
            return (a.pose.position() - s.at).norm() < (b.pose.position() - s.at).norm();
          });
      order(near->number, *s.role);
      players.erase(near);
    }
    for (const Player& p : players) order(p.number, defender_);
  }
  void order(int number, const std::string& role) {
    if (number >= 1 && number <= static_cast<int>(kMaxAssignedPlayers))
      orders_[static_cast<std::size_t>(number - 1)] = roleId(team_, role);
  }

  const TeamDef& team_;
  int number_;
  std::string captain_, chaser_, attacker_, defender_;
  std::array<std::uint8_t, kMaxAssignedPlayers> orders_{};
};

const AssignmentRegistration reg{"captain", [](const TeamDef& team, int number, Diagnostics& diag) {
                                   return std::make_unique<CaptainRule>(team, number, diag);
                                 }};

}  // namespace
}  // namespace libero
