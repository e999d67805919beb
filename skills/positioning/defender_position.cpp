// DefenderPosition: Bembelbots' defender. Ball in the own half: stand between the own goal centre
// and the ball, `defender.distance` in front of the ball (never more than a fraction of the way
// to the goal). Ball in the opponent half: hold the defensive line x = defender.line_x, tracking
// the ball's y scaled. A LineDefense tuner moves the line by changing defender.line_x.
#include "skill_support.hpp"

namespace libero::positioning {

namespace {

class DefenderPosition final : public Skill {
 public:
  explicit DefenderPosition(NodeConfig& c)
      : Skill(c),
        ball_(c.input<Vec2>("ball")),
        target_(c.output<Pose2>("target")),
        distance_(c.param<double>("defender.distance")),
        maxFraction_(c.param<double>("defender.max_fraction")),
        lineX_(c.param<double>("defender.line_x")),
        yScale_(c.param<double>("defender.y_scale")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const WorldModel& w = *ctx.world;
    const Vec2 ball = ball_.getOr(ctx, w.ballField);
    const Vec2 goal = w.ownGoal();
    Vec2 p;
    if (ball.x() < 0) {
      const Vec2 toGoal = goal - ball;
      const double len = toGoal.norm();
      const double d = std::min(distance_.get(ctx), maxFraction_.get(ctx) * len);
      p = len < 1e-9 ? goal : Vec2(ball + toGoal * (d / len));
    } else {
      const double margin = 0.3;  // stay inside the touch lines
      const double ymax = std::max(0.0, w.fieldWidth / 2 - margin);
      p = {lineX_.get(ctx), std::clamp(yScale_.get(ctx) * ball.y(), -ymax, ymax)};
    }
    const Pose2 pose = poseFacing(p, ball, 0.0);
    target_.set(ctx, pose);
    ctx.command().walkTo(pose);
    return Status::Running;
  }

  Input<Vec2> ball_;
  Output<Pose2> target_;
  Param<double> distance_, maxFraction_, lineX_, yScale_;
};

}  // namespace

void registerDefenderPosition(Registry& r) {
  NodeManifest m;
  m.id = "DefenderPosition";
  m.category = NodeCategory::Action;
  m.description =
      "Defender: between own goal centre and ball when the ball is in the own half, else on the "
      "defensive line x = defender.line_x tracking the ball's y; faces the ball (RUNNING)";
  m.ports = {inputPort("ball", ValueType::Vec2, "the ball, field frame", std::string("{ball_pos}")),
             outputPort("target", ValueType::Pose2, "the pose the defender walks to",
                        std::string("{defender_target}"))};
  m.params = {param("defender.distance", 1.0, 0.2, 4.5, "m",
                    "distance from the ball toward the own goal when the ball is in the own half"),
              param("defender.max_fraction", 0.6, 0.1, 1.0, "",
                    "at most this fraction of the ball-goal distance from the ball"),
              param("defender.line_x", -2.0, -4.5, 4.5, "m",
                    "x of the defensive line held while the ball is in the opponent half"),
              param("defender.y_scale", 0.5, 0.0, 1.0, "", "the line's y = this × ball y")};
  r.addSkill<DefenderPosition>(std::move(m));
}

}  // namespace libero::positioning
