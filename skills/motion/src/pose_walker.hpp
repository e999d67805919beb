#pragma once
// Walking to a field pose, the one body of WalkToPose and WalkToKickoff: P-control within the
// walk limits; SUCCESS, with a stop, once within the position and heading tolerances.
#include <libero/behavior.hpp>
#include <libero/node.hpp>
#include <libero_skills/shared_params.hpp>
#include <libero_skills/walk_control.hpp>

#include <vector>

namespace libero::skills {

class PoseWalker {
 public:
  explicit PoseWalker(NodeConfig& c)
      : maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        posTol_(c.param<double>("walk.position_tolerance")),
        angleTol_(c.param<double>("walk.angle_tolerance")) {}

  // The parameters the walker reads, for the skill's manifest.
  static std::vector<ParamSpec> params() {
    return {walkMaxSpeedParam(), walkMaxTurnParam(), positionToleranceParam(),
            angleToleranceParam()};
  }

  Status step(TickContext& ctx, const WorldModel& w, const Pose2& target) const {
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

 private:
  Param<double> maxSpeed_, maxTurn_, posTol_, angleTol_;
};

}  // namespace libero::skills
