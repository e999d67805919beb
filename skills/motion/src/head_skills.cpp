// LookAtBall and ScanForBall: the head skills. Head commands are independent of the body
// (motion.hpp), so LookAtBall can run beside a walking skill in a Parallel.
#include <libero_skills/ball_estimate.hpp>

#include "motion_skills.hpp"

namespace libero::skills {
namespace {

constexpr double kCameraHeight = 0.5;  // m, for the pitch toward a ball on the ground

// Turns the head toward the last known ball; RUNNING until halted. Without a ball estimate it
// keeps the head straight ahead.
class LookAtBall final : public Skill {
 public:
  explicit LookAtBall(NodeConfig& c)
      : Skill(c),
        maxYaw_(c.param<double>("head.max_yaw")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    if (!b.known) {
      ctx.command().head(0, 0.3);
      return Status::Running;
    }
    ctx.command().head(clampAbs(angleOf(b.relative), maxYaw_.get(ctx)),
                       std::atan2(kCameraHeight, b.distance()));
    return Status::Running;
  }
  Param<double> maxYaw_, knownAge_;
};

// Sweeps the head left and right (a triangle wave) while the body turns in place, so the
// camera covers the whole circle; SUCCESS as soon as the robot sees the ball.
class ScanForBall final : public Skill {
 public:
  explicit ScanForBall(NodeConfig& c)
      : Skill(c),
        scanYaw_(c.param<double>("head.scan_yaw")),
        scanSpeed_(c.param<double>("head.scan_speed")),
        turnSpeed_(c.param<double>("scan.turn_speed")) {}

 private:
  Status onStart(TickContext& ctx) override {
    start_ = ctx.time;
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    if (w.ballSeen) {
      ctx.command().stop();
      return Status::Success;
    }
    const double amplitude = scanYaw_.get(ctx);
    const double period = amplitude > 0 ? 4 * amplitude / std::max(scanSpeed_.get(ctx), 1e-3) : 1.0;
    const double phase = std::fmod(ctx.time - start_, period) / period;  // 0..1
    const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;      // -1..1..-1
    ctx.command().head(amplitude * tri, 0.35);
    ctx.command().setVelocity(0, 0, turnSpeed_.get(ctx));
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }
  Param<double> scanYaw_, scanSpeed_, turnSpeed_;
  double start_ = 0;
};

}  // namespace

void registerHeadSkills(Registry& r) {
  NodeManifest look;
  look.id = "LookAtBall";
  look.category = NodeCategory::Action;
  look.description =
      "Points the head at the last known ball (own or team ball); RUNNING until halted";
  look.params = {param("head.max_yaw", 2.0, 0.0, 3.15, "rad", "head yaw limit"),
                 ballKnownAgeParam()};
  r.addSkill<LookAtBall>(look);

  NodeManifest scan;
  scan.id = "ScanForBall";
  scan.category = NodeCategory::Action;
  scan.description = "Sweeps the head and turns the body in place; SUCCESS when the ball is seen";
  scan.params = {
      param("head.scan_yaw", 1.6, 0.0, 2.1, "rad", "head sweep amplitude to each side"),
      param("head.scan_speed", 2.0, 0.1, 6.0, "rad/s", "head sweep speed"),
      param("scan.turn_speed", 0.8, -1.5, 1.5, "rad/s", "body turn rate while scanning (+: left)")};
  r.addSkill<ScanForBall>(scan);
}

}  // namespace libero::skills
