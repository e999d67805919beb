// Conditions on the ball estimate.
#include "condition_skills.hpp"

namespace libero::skills {
namespace {

class BallSeen final : public SyncSkill {
 public:
  explicit BallSeen(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext& ctx) override {
    return fromBool(requireWorld(ctx, info()).ballSeen);
  }
};

class BallKnown final : public SyncSkill {
 public:
  explicit BallKnown(NodeConfig& c) : SyncSkill(c), knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    return fromBool(estimateBall(requireWorld(ctx, info()), knownAge_.get(ctx)).known);
  }
  Param<double> knownAge_;
};

class BallNear final : public SyncSkill {
 public:
  explicit BallNear(NodeConfig& c)
      : SyncSkill(c),
        distance_(c.input<double>("distance")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const BallEstimate b = estimateBall(requireWorld(ctx, info()), knownAge_.get(ctx));
    return fromBool(b.known && b.distance() < distance_.get(ctx));
  }
  Input<double> distance_;
  Param<double> knownAge_;
};

class HasBall final : public SyncSkill {
 public:
  explicit HasBall(NodeConfig& c)
      : SyncSkill(c),
        reach_(c.param<double>("ball.reach")),
        halfWidth_(c.param<double>("ball.kick_half_width")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const BallEstimate b = estimateBall(requireWorld(ctx, info()), knownAge_.get(ctx));
    return fromBool(b.known && b.own && b.relative.x() > 0 && b.distance() <= reach_.get(ctx) &&
                    std::abs(b.relative.y()) <= halfWidth_.get(ctx));
  }
  Param<double> reach_, halfWidth_, knownAge_;
};

// The ball (what would be shot) is closer to the opponent goal centre than the shooting
// distance; FAILURE when the ball is unknown.
class InShootingRange final : public SyncSkill {
 public:
  explicit InShootingRange(NodeConfig& c)
      : SyncSkill(c),
        range_(c.param<double>("striker.shoot_distance")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    return fromBool(b.known && (w.opponentGoal() - b.field).norm() < range_.get(ctx));
  }
  Param<double> range_, knownAge_;
};

class BallInOwnHalf final : public SyncSkill {
 public:
  explicit BallInOwnHalf(NodeConfig& c)
      : SyncSkill(c), knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    const BallEstimate b = estimateBall(requireWorld(ctx, info()), knownAge_.get(ctx));
    return fromBool(b.known && b.field.x() < 0);
  }
  Param<double> knownAge_;
};

}  // namespace

void registerBallConditions(Registry& r) {
  r.addSkill<BallSeen>(conditionManifest("BallSeen", "The robot sees the ball this cycle"));
  r.addSkill<BallKnown>(conditionManifest(
      "BallKnown", "The own sighting is younger than ball.known_age, or a teammate's is", {},
      {ballKnownAgeParam()}));
  r.addSkill<BallNear>(
      conditionManifest("BallNear", "The known ball is closer than `distance` to the robot",
                        {inputPort("distance", ValueType::Double, "m (robot centre to ball centre)",
                                   std::string("0.5"))},
                        {ballKnownAgeParam()}));
  r.addSkill<HasBall>(
      conditionManifest("HasBall",
                        "The robot's own ball is in front of it, within ball.reach and "
                        "ball.kick_half_width to the side (it can kick)",
                        {}, {ballReachParam(), ballKickHalfWidthParam(), ballKnownAgeParam()}));
  r.addSkill<InShootingRange>(conditionManifest(
      "InShootingRange",
      "The known ball is closer to the opponent goal centre than striker.shoot_distance", {},
      {param("striker.shoot_distance", 2.5, 0.5, 9.0, "m",
             "shoot when the ball is this close to the opponent goal"),
       ballKnownAgeParam()}));
  r.addSkill<BallInOwnHalf>(conditionManifest(
      "BallInOwnHalf", "The known ball is in the own half (x < 0)", {}, {ballKnownAgeParam()}));
}

}  // namespace libero::skills
