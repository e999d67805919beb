// ClearBall: gets behind the ball and kicks it away from the own goal, forward or to the side,
// never back toward the own goal line; the kick runs under the kick lock.
#include "ball_control.hpp"
#include "ball_skills.hpp"

namespace libero::skills {
namespace {

class ClearBall final : public Skill {
 public:
  explicit ClearBall(NodeConfig& c)
      : Skill(c),
        maxAngle_(c.param<double>("ball.clear_max_angle")),
        angleTol_(c.param<double>("ball.clear_angle_tolerance")),
        strength_(c.param<double>("ball.clear_strength")),
        speed_(c.param<double>("ball.approach_speed")),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        reach_(c.param<double>("ball.reach")),
        halfWidth_(c.param<double>("ball.kick_half_width")),
        kickDistance_(c.param<double>("ball.kick_distance")),
        lockTime_(c.param<double>("ball.kick_lock_time")),
        release_(c.param<double>("ball.kick_lock_release")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override {
    lock_.cancel();
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    if (lock_.active())
      return lock_.update(ctx.time, w.ballRelative.norm(), lockTime_.get(ctx), release_.get(ctx),
                          ctx.command());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known) {
      ctx.command().stop();
      return Status::Failure;
    }
    // Away from the own goal centre, within +-clear_max_angle of straight forward.
    const double direction = clampAbs(angleOf(b.field - w.ownGoal()), maxAngle_.get(ctx));
    const Vec2 target = b.field + 3.0 * unitVector(direction);
    if (b.own && ballInFront(b, reach_.get(ctx), halfWidth_.get(ctx)) &&
        std::abs(wrapAngle(direction - w.self.theta)) <= angleTol_.get(ctx)) {
      lock_.start(ctx.time, direction, strength_.get(ctx));
      return lock_.update(ctx.time, b.distance(), lockTime_.get(ctx), release_.get(ctx),
                          ctx.command());
    }
    const Twist t = approachTwist(w.self, b, target, kickDistance_.get(ctx),
                                  std::min(speed_.get(ctx), maxSpeed_.get(ctx)), maxTurn_.get(ctx));
    ctx.command().setVelocity(t.vx, t.vy, t.omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override {
    lock_.cancel();
    stopIfUncommanded(ctx);
  }

  Param<double> maxAngle_, angleTol_, strength_, speed_, maxSpeed_, maxTurn_, reach_, halfWidth_,
      kickDistance_, lockTime_, release_, knownAge_;
  KickLock lock_;
};

}  // namespace

void registerClearBall(Registry& r) {
  NodeManifest m;
  m.id = "ClearBall";
  m.category = NodeCategory::Action;
  m.description =
      "Gets behind the ball and kicks it away from the own goal (forward or to the side, within "
      "ball.clear_max_angle of straight ahead) under the kick lock; SUCCESS after the kick; "
      "FAILURE when the "
      "ball is unknown";
  m.params = {param("ball.clear_max_angle", 1.0, 0.0, 1.57, "rad",
                    "largest angle of a clearing kick from straight forward"),
              param("ball.clear_angle_tolerance", 0.4, 0.05, 1.0, "rad",
                    "heading tolerance before a clearing kick"),
              param("ball.clear_strength", 1.0, 0.0, 1.0, "", "strength of a clearing kick"),
              ballApproachSpeedParam(),
              walkMaxSpeedParam(),
              walkMaxTurnParam(),
              ballReachParam(),
              ballKickHalfWidthParam(),
              kickDistanceParam(),
              kickLockTimeParam(),
              kickLockReleaseParam(),
              ballKnownAgeParam()};
  r.addSkill<ClearBall>(m);
}

}  // namespace libero::skills
