// `dynamic_striker`: the robot with the smallest time to reach the ball strikes; a striker that
// yields takes the role the new striker had. Hysteresis: a robot only takes the striker role
// from a teammate that is slower by more than `hysteresis` seconds. Two strikers resolve within
// one message delay: the slower one (tie: the higher number) yields. Without any fresh message
// a robot strikes iff it is the closest (with the same hysteresis) of the robots it perceives.
// Option `keep` names a role that never takes part (usually the goalkeeper): its robots keep it,
// never strike and do not count as candidates, so the goal is never left empty by a swap.
#include "team/assignment/options.hpp"

#include <array>

namespace libero {
namespace {

class DynamicStriker final : public AssignmentRule {
 public:
  DynamicStriker(const TeamDef& team, int number, Diagnostics& diag) : number_(number) {
    assignment::Options o(team, diag, {"striker", "hysteresis", "walk_speed", "keep"});
    striker_ = o.role("striker", "striker");
    if (team.assignmentOptions.count("keep")) keep_ = o.role("keep", "");
    hysteresis_ = o.number("hysteresis", 1.0);
    walkSpeed_ = o.number("walk_speed", 0.3);
    const std::string& initial = o.initialRole(number);
    for (const auto& [key, r] : team.roles)
      if (key != striker_ && key != keep_ && fallback_.empty()) fallback_ = key;
    if (!initial.empty() && initial != striker_) fallback_ = initial;
  }

  std::string decide(const AssignmentInput& in) override {
    const double now = in.world.time;
    const double mine = in.timeToBall;
    if (!keep_.empty() && in.role == keep_) return in.role;
    const bool striking = in.role == striker_;
    if (!striking) previous_ = in.role;
    if (!in.inbox.hearsAnyone(now)) return alone(in, striking);

    const PerceivedRobot* yieldTo = nullptr;
    double bestOther = 1e9;
    bool anyStriker = false;
    for (const auto& r : in.world.teammates) {
      const TeamInbox::Entry* e = in.inbox.fresh(r.number, now);
      if (!e || e->message.penalized || r.number < 1 || r.number > 7) continue;
      if (!keep_.empty() && r.role == keep_) continue;
      auto& seen = since_[static_cast<std::size_t>(r.number)];
      if (r.role == striker_) {
        anyStriker = true;
        if (seen < 0) seen = now;
      } else {
        seen = -1;
        if (!r.role.empty()) lastRole_[static_cast<std::size_t>(r.number)] = r.role;
      }
      bestOther = std::min(bestOther, r.timeToBall);
      if (!striking) continue;
      const bool beatsMe = r.timeToBall < mine || (r.timeToBall == mine && r.number < number_);
      if ((r.role == striker_ && beatsMe) || r.timeToBall < mine - hysteresis_) {
        if (!yieldTo || r.timeToBall < yieldTo->timeToBall) yieldTo = &r;
      }
    }
    if (striking) {
      if (!yieldTo) return striker_;
      return yieldRole(*yieldTo, now);
    }
    // Take over when clearly faster than everyone, or when nobody strikes and I am the fastest.
    if (mine < 1e8 && (mine < bestOther - hysteresis_ || (!anyStriker && mine <= bestOther))) {
      strikerSince_ = now;
      return striker_;
    }
    return in.role;
  }

 private:
  // Without messages: compare with the teammates I perceive, from their poses.
  std::string alone(const AssignmentInput& in, bool striking) {
    if (in.timeToBall >= 1e8) return in.role;  // no ball: nothing to decide on, keep the role
    double best = 1e9;
    for (const auto& r : in.world.teammates)
      if (!r.fallen && (keep_.empty() || r.role != keep_))
        best = std::min(best, estimateTimeToBall(r.pose, in.world.ballField, walkSpeed_));
    if (striking) return in.timeToBall > best + hysteresis_ ? restore() : striker_;
    if (in.timeToBall < best - hysteresis_) {
      strikerSince_ = in.world.time;
      return striker_;
    }
    return in.role;
  }
  std::string restore() const {
    return !previous_.empty() && previous_ != striker_ ? previous_ : fallback_;
  }
  // A striker that yields to a newer striker takes that robot's former role (the swap); one that
  // became striker after the other (both took it at once) goes back to its own former role.
  std::string yieldRole(const PerceivedRobot& other, double now) {
    (void)now;
    const auto n = static_cast<std::size_t>(other.number);
    const bool otherIsNewer = since_[n] >= 0 && since_[n] > strikerSince_;
    if (otherIsNewer && !lastRole_[n].empty() && lastRole_[n] != striker_) return lastRole_[n];
    return restore();
  }

  int number_;
  std::string striker_, keep_, fallback_, previous_;
  double hysteresis_ = 1.0, walkSpeed_ = 0.3, strikerSince_ = -1e9;
  std::array<std::string, 8> lastRole_{};
  std::array<double, 8> since_{-1, -1, -1, -1, -1, -1, -1, -1};
};

const AssignmentRegistration reg{"dynamic_striker",
                                 [](const TeamDef& team, int number, Diagnostics& diag) {
                                   return std::make_unique<DynamicStriker>(team, number, diag);
                                 }};

}  // namespace
}  // namespace libero
