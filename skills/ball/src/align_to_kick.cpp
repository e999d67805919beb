// AlignToKick: the adjust phase before a kick (Inha-United). Only lateral velocity and rotation:
// the robot turns around the ball until it faces the target with the ball centred in front.
#include "ball_control.hpp"
#include "ball_skills.hpp"

namespace libero::skills {
namespace {

class AlignToKick final : public Skill {
 public:
  explicit AlignToKick(NodeConfig& c)
      : Skill(c),
        target_(c.input<Vec2>("target")),
        tolerance_(c.param<double>("ball.align_tolerance")),
        toleranceBox_(c.param<double>("ball.align_tolerance_box")),
        lateralTol_(c.param<double>("ball.align_lateral_tolerance")),
        reach_(c.param<double>("ball.reach")),
        knownAge_(c.param<double>("ball.known_age")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const BallEstimate b = estimateBall(w, knownAge_.get(ctx));
    // Not near the ball: aligning cannot help, the tree must approach first.
    if (!b.known || b.distance() > 2 * reach_.get(ctx) || b.relative.x() <= 0) {
      ctx.command().stop();
      return Status::Failure;
    }
    const double headingError = wrapAngle(angleOf(target_.get(ctx) - b.field) - w.self.theta);
    const double tol =
        inOpponentPenaltyArea(w, b.field) ? toleranceBox_.get(ctx) : tolerance_.get(ctx);
    const double lateral = b.relative.y();
    if (std::abs(headingError) <= tol && std::abs(lateral) <= lateralTol_.get(ctx)) {
      ctx.command().stop();
      return Status::Success;
    }
    // Turning by omega swings the ball sideways in the robot frame at -omega * x; the sideways
    // step cancels that (an orbit around the ball) and centres the ball.
    const double omega = clampAbs(1.5 * headingError, 0.8);
    const double vy = clampAbs(2.0 * lateral - omega * b.relative.x(), 0.2);
    ctx.command().setVelocity(0.0, vy, omega);
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Vec2> target_;
  Param<double> tolerance_, toleranceBox_, lateralTol_, reach_, knownAge_;
};

}  // namespace

void registerAlignToKick(Registry& r) {
  NodeManifest m;
  m.id = "AlignToKick";
  m.category = NodeCategory::Action;
  m.description =
      "Adjusts before a kick with sideways steps and rotation only (vx = 0) until facing the "
      "target with the "
      "ball centred; relaxed tolerance in the opponent penalty area; FAILURE when the ball is not "
      "near";
  m.ports = {
      inputPort("target", ValueType::Vec2, "kick target, field frame", std::string("4.5;0"))};
  m.params = {param("ball.align_tolerance", 0.1, 0.01, 1.0, "rad",
                    "heading tolerance outside the penalty area"),
              param("ball.align_tolerance_box", 0.25, 0.01, 1.0, "rad",
                    "heading tolerance with the ball in the opponent penalty area (quick shot)"),
              param("ball.align_lateral_tolerance", 0.04, 0.005, 0.2, "m",
                    "ball this close to the robot's axis"),
              ballReachParam(), ballKnownAgeParam()};
  r.addSkill<AlignToKick>(m);
}

}  // namespace libero::skills
