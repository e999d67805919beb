// ApproachBall: walk behind the ball facing the kick target; SUCCESS with the ball in reach.
#include "ball_control.hpp"
#include "ball_skills.hpp"

namespace libero::skills {
namespace {

class ApproachBall final : public Skill {
 public:
  explicit ApproachBall(NodeConfig& c)
      : Skill(c),
        target_(c.input<Vec2>("target")),
        speed_(c.param<double>("ball.approach_speed")),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        reach_(c.param<double>("ball.reach")),
        halfWidth_(c.param<double>("ball.kick_half_width")),
        kickDistance_(c.param<double>("ball.kick_distance")),
        angleTol_(c.param<double>("ball.approach_angle_tolerance")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known) {
      ctx.command().stop();
      return Status::Failure;  // nothing to approach: a search behaviour's turn
    }
    const Vec2& target = target_.get(ctx);
    const double headingError = wrapAngle(angleOf(target - b.field) - w.self.theta);
    if (ballInFront(b, reach_.get(ctx), halfWidth_.get(ctx)) &&
        std::abs(headingError) <= angleTol_.get(ctx)) {
      ctx.command().stop();
      return Status::Success;
    }
    const double speed = std::min(speed_.get(ctx), maxSpeed_.get(ctx));
    const Twist t =
        approachTwist(w.self, b, target, kickDistance_.get(ctx), speed, maxTurn_.get(ctx));
    ctx.command().setVelocity(t.vx, t.vy, t.omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Vec2> target_;
  Param<double> speed_, maxSpeed_, maxTurn_, reach_, halfWidth_, kickDistance_, angleTol_,
      knownAge_;
};

}  // namespace

void registerApproachBall(Registry& r) {
  NodeManifest m;
  m.id = "ApproachBall";
  m.category = NodeCategory::Action;
  m.description =
      "Walks behind the ball facing the target (circling it when on the wrong side); SUCCESS with "
      "the "
      "ball in reach and the heading roughly on the target; FAILURE when the ball is unknown";
  m.ports = {inputPort("target", ValueType::Vec2, "where the ball shall go next, field frame",
                       std::string("4.5;0"))};
  m.params = {ballApproachSpeedParam(),
              walkMaxSpeedParam(),
              walkMaxTurnParam(),
              ballReachParam(),
              ballKickHalfWidthParam(),
              kickDistanceParam(),
              approachAngleToleranceParam(),
              ballKnownAgeParam()};
  r.addSkill<ApproachBall>(m);
}

}  // namespace libero::skills
