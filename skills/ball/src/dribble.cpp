// Dribble: pushes the ball toward a target by walking through it slowly.
#include "ball_control.hpp"
#include "ball_skills.hpp"

namespace libero::skills {
namespace {

class Dribble final : public Skill {
 public:
  explicit Dribble(NodeConfig& c)
      : Skill(c),
        target_(c.input<Vec2>("target")),
        dribbleSpeed_(c.param<double>("ball.dribble_speed")),
        approachSpeed_(c.param<double>("ball.approach_speed")),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known) {
      ctx.command().stop();
      return Status::Failure;
    }
    const Vec2& target = target_.get(ctx);
    // Behind the ball and close: walk through it at dribble speed; else get behind it first.
    const double kickHeading = angleOf(target - b.field);
    const bool behind = b.distance() < 0.5 && b.relative.x() > 0 &&
                        std::abs(wrapAngle(kickHeading - w.self.theta)) < 0.5;
    const double speed =
        std::min(behind ? dribbleSpeed_.get(ctx) : approachSpeed_.get(ctx), maxSpeed_.get(ctx));
    const Twist t = approachTwist(w.self, b, target, -0.3, speed, maxTurn_.get(ctx));
    ctx.command().setVelocity(t.vx, t.vy, t.omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Vec2> target_;
  Param<double> dribbleSpeed_, approachSpeed_, maxSpeed_, maxTurn_, knownAge_;
};

}  // namespace

void registerDribble(Registry& r) {
  NodeManifest m;
  m.id = "Dribble";
  m.category = NodeCategory::Action;
  m.description =
      "Pushes the ball toward the target by walking through it at ball.dribble_speed (gets behind "
      "it first); "
      "RUNNING; FAILURE when the ball is unknown";
  m.ports = {inputPort("target", ValueType::Vec2, "where to push the ball, field frame",
                       std::string("4.5;0"))};
  m.params = {
      param("ball.dribble_speed", 0.2, 0.0, 1.0, "m/s", "walking speed while pushing the ball"),
      ballApproachSpeedParam(), walkMaxSpeedParam(), walkMaxTurnParam(), ballKnownAgeParam()};
  r.addSkill<Dribble>(m);
}

}  // namespace libero::skills
