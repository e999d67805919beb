// WalkToPose: P-controlled walk to a field pose; SUCCESS within the tolerances.
#include <libero_skills/walk_control.hpp>

#include "motion_skills.hpp"

namespace libero::skills {
namespace {

class WalkToPose final : public Skill {
 public:
  explicit WalkToPose(NodeConfig& c)
      : Skill(c),
        target_(c.input<Pose2>("target")),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        posTol_(c.param<double>("walk.position_tolerance")),
        angleTol_(c.param<double>("walk.angle_tolerance")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const Pose2& target = target_.get(ctx);
    const double dist = (target.position() - w.self.position()).norm();
    if (dist <= posTol_.get(ctx) &&
        std::abs(wrapAngle(target.theta - w.self.theta)) <= angleTol_.get(ctx)) {
      ctx.command().stop();
      return Status::Success;
    }
    WalkLimits lim;
    lim.maxSpeed = maxSpeed_.get(ctx);
    lim.maxTurn = maxTurn_.get(ctx);
    const Twist t = walkToPose(w.self, target, lim);
    ctx.command().setVelocity(t.vx, t.vy, t.omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Pose2> target_;
  Param<double> maxSpeed_, maxTurn_, posTol_, angleTol_;
};

}  // namespace

void registerWalkToPose(Registry& r) {
  NodeManifest m;
  m.id = "WalkToPose";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to a field pose (P-control, omnidirectional near it); SUCCESS within the tolerances";
  m.ports = {inputPort("target", ValueType::Pose2, "pose to reach, field frame (x;y;theta)")};
  m.params = {walkMaxSpeedParam(), walkMaxTurnParam(), positionToleranceParam(),
              angleToleranceParam()};
  r.addSkill<WalkToPose>(m);
}

}  // namespace libero::skills
