// Conditions on the team: who leads the attack, whether an opponent controls the ball.
#include "condition_skills.hpp"

#include <limits>

namespace libero::skills {
namespace {

// "I lead the attack": my time to the ball (distance / walking speed + bearing / turn rate) is
// the smallest among the teammates' reported `timeToBall` (team messages). Hysteresis: a leader
// keeps the lead until a teammate is faster by `team.lead_margin`, and a non-leader takes it
// only when faster by that margin; the first evaluation has no history and takes the lead on
// the smaller time (ties: the lower player number), so two robots starting together never both
// wait. SUCCESS when no teammate is known (standing teammates that report nothing, fallen ones
// and the robot itself are ignored). Writes its own estimate to `time_to_ball`, for the team
// message.
class LeadsAttack final : public SyncSkill {
 public:
  explicit LeadsAttack(NodeConfig& c)
      : SyncSkill(c),
        timeToBall_(c.output<double>("time_to_ball")),
        margin_(c.param<double>("team.lead_margin")),
        speed_(c.param<double>("walk.max_speed")),
        turn_(c.param<double>("walk.max_turn")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  static constexpr double kUnknown = 1e9;

  Status evaluate(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    double mine = kUnknown;
    if (b.known)
      mine = b.distance() / std::max(speed_.get(ctx), 1e-3) +
             std::abs(angleOf(b.relative)) / std::max(turn_.get(ctx), 1e-3);
    timeToBall_.set(ctx, mine);

    double best = std::numeric_limits<double>::infinity();
    int bestNumber = 0;
    for (const PerceivedRobot& t : w.teammates) {
      if (t.number == w.number || t.fallen) continue;
      // Without a team message, estimate the teammate's time from where it is perceived, so
      // that the team still spreads out when messages are lost.
      double theirs = t.timeToBall;
      if (theirs >= kUnknown) {
        if (!b.known) continue;
        const Vec2 d = b.field - t.pose.position();
        const double bearing = std::remainder(std::atan2(d.y(), d.x()) - t.pose.theta, 2 * M_PI);
        theirs = d.norm() / std::max(speed_.get(ctx), 1e-3) +
                 std::abs(bearing) / std::max(turn_.get(ctx), 1e-3);
      }
      if (theirs < best || (theirs == best && t.number < bestNumber)) {
        best = theirs;
        bestNumber = t.number;
      }
    }
    if (bestNumber == 0) {
      leading_ = true;
      decided_ = true;
      return Status::Success;
    }
    const double margin = margin_.get(ctx);
    if (!decided_)
      leading_ = mine < best || (mine == best && w.number < bestNumber);
    else if (leading_)
      leading_ = mine <= best + margin;
    else
      leading_ = mine + margin < best;
    decided_ = true;
    return fromBool(leading_);
  }

  Output<double> timeToBall_;
  Param<double> margin_, speed_, turn_, knownAge_;
  bool leading_ = false, decided_ = false;
};

// An opponent is closer to the ball than any of us and within ball.opponent_control_distance.
class OpponentHasBall final : public SyncSkill {
 public:
  explicit OpponentHasBall(NodeConfig& c)
      : SyncSkill(c),
        control_(c.param<double>("ball.opponent_control_distance")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known) return Status::Failure;
    double theirs = std::numeric_limits<double>::infinity();
    for (const PerceivedRobot& o : w.opponents)
      theirs = std::min(theirs, (o.pose.position() - b.field).norm());
    double ours = (w.self.position() - b.field).norm();
    for (const PerceivedRobot& t : w.teammates)
      if (t.number != w.number) ours = std::min(ours, (t.pose.position() - b.field).norm());
    return fromBool(theirs <= control_.get(ctx) && theirs < ours);
  }
  Param<double> control_, knownAge_;
};

}  // namespace

void registerTeamConditions(Registry& r) {
  r.addSkill<LeadsAttack>(
      conditionManifest("LeadsAttack",
                        "My time to the ball is the smallest of the team's (with hysteresis); "
                        "SUCCESS when no teammate is known",
                        {outputPort("time_to_ball", ValueType::Double,
                                    "my time-to-ball estimate, s (for the team message)",
                                    std::string("{time_to_ball}"))},
                        {param("team.lead_margin", 0.5, 0.0, 10.0, "s",
                               "hysteresis: the lead changes hands only for this much gain"),
                         walkMaxSpeedParam(), walkMaxTurnParam(), ballKnownAgeParam()}));
  r.addSkill<OpponentHasBall>(conditionManifest(
      "OpponentHasBall",
      "An opponent is closer to the ball than any of us and within ball.opponent_control_distance",
      {},
      {param("ball.opponent_control_distance", 0.5, 0.1, 3.0, "m",
             "an opponent this close controls the ball"),
       ballKnownAgeParam()}));
}

}  // namespace libero::skills
