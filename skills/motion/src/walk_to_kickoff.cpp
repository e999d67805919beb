// WalkToKickoff: walk to the own kick-off pose during Ready. The poses are those of sim2d's
// defaults, so the simulator's "all positioned" rule ends Ready early: goalkeeper (1) in the
// goal, the others spread in the own half; with the own kick-off, number 2 takes the centre.
#include <libero_skills/walk_control.hpp>

#include "motion_skills.hpp"

#include <array>

namespace libero::skills {
namespace {

// For the default 9 m x 6 m field, as fractions of half length / half width so a bigger field
// scales them.
constexpr std::array<std::array<double, 2>, 7> kSpread{{{-4.2 / 4.5, 0},
                                                        {-1.0 / 4.5, 0},
                                                        {-2.0 / 4.5, 1.2 / 3.0},
                                                        {-2.0 / 4.5, -1.2 / 3.0},
                                                        {-3.2 / 4.5, -0.5 / 3.0},
                                                        {-1.2 / 4.5, 2.2 / 3.0},
                                                        {-1.2 / 4.5, -2.2 / 3.0}}};

Pose2 kickoffPose(const WorldModel& w) {
  if (w.kickoffOwn && w.number == 2) return Pose2{-0.5, 0, 0};
  const std::size_t i = static_cast<std::size_t>(std::clamp(w.number, 1, 7) - 1);
  return Pose2{kSpread[i][0] * w.fieldLength / 2, kSpread[i][1] * w.fieldWidth / 2, 0};
}

class WalkToKickoff final : public Skill {
 public:
  explicit WalkToKickoff(NodeConfig& c)
      : Skill(c),
        maxSpeed_(c.param<double>("walk.max_speed")),
        maxTurn_(c.param<double>("walk.max_turn")),
        posTol_(c.param<double>("walk.position_tolerance")),
        angleTol_(c.param<double>("walk.angle_tolerance")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const Pose2 target = kickoffPose(w);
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
  Param<double> maxSpeed_, maxTurn_, posTol_, angleTol_;
};

}  // namespace

void registerWalkToKickoff(Registry& r) {
  NodeManifest m;
  m.id = "WalkToKickoff";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to the own number's kick-off pose (goalkeeper in goal, others spread in the own half; "
      "number 2 at the centre with the own kick-off); SUCCESS there";
  m.params = {walkMaxSpeedParam(), walkMaxTurnParam(), positionToleranceParam(),
              angleToleranceParam()};
  r.addSkill<WalkToKickoff>(m);
}

}  // namespace libero::skills
