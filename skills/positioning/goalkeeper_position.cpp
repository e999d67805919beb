// GoalkeeperPosition: Inha-United's goalkeeper Hold. The keeper stands on a segment parallel to
// its goal line, where the line from the predicted ball to the goal centre crosses it: there the
// shooting angle left beside it is smallest.
#include "ball_filter.hpp"
#include "skill_support.hpp"

namespace libero::positioning {

namespace {

class GoalkeeperPosition final : public Skill {
 public:
  explicit GoalkeeperPosition(NodeConfig& c)
      : Skill(c),
        ball_(c.input<Vec2>("ball")),
        target_(c.output<Pose2>("target")),
        depth_(c.param<double>("goalkeeper.depth")),
        maxLateral_(c.param<double>("goalkeeper.max_lateral")),
        predictionTime_(c.param<double>("goalkeeper.prediction_time")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const WorldModel& w = *ctx.world;
    filter_.update(ctx.time, w.ballSeen, w.ballField);
    // Without an own sighting the keeper uses the `ball` port (e.g. the team ball), unpredicted.
    const bool own = filter_.initialized() && w.ballAge < kOwnBallMaxAge;
    const Vec2 ball = own ? filter_.position() : ball_.getOr(ctx, w.ballField);
    const Vec2 predicted = own ? filter_.predict(predictionTime_.get(ctx)) : ball;
    const Pose2 pose = poseFacing(holdPoint(w, predicted, ctx), ball, 0.0);
    target_.set(ctx, pose);
    ctx.command().walkTo(pose);
    return Status::Running;
  }

  Vec2 holdPoint(const WorldModel& w, const Vec2& ball, const TickContext& ctx) const {
    const Vec2 goal = w.ownGoal();
    const double x = goal.x() + depth_.get(ctx);
    const double lateral = maxLateral_.get(ctx);
    double y;
    if (ball.x() - goal.x() > 1e-6 && ball.x() > x) {
      const double t = (x - goal.x()) / (ball.x() - goal.x());  // along goal → ball
      y = goal.y() + t * (ball.y() - goal.y());
    } else {  // the ball is level with or behind the keeper's line: guard that post
      y = ball.y();
    }
    return {x, std::clamp(y, -lateral, lateral)};
  }

  static constexpr double kOwnBallMaxAge = 3.0;  // s, as ball_known (world_keys.hpp)
  Input<Vec2> ball_;
  Output<Pose2> target_;
  Param<double> depth_, maxLateral_, predictionTime_;
  BallFilter filter_;
};

}  // namespace

void registerGoalkeeperPosition(Registry& r) {
  NodeManifest m;
  m.id = "GoalkeeperPosition";
  m.category = NodeCategory::Action;
  m.description =
      "Goalkeeper hold: stands where the line from the Kalman-predicted ball to the own goal "
      "centre crosses a segment in front of the goal, facing the ball (RUNNING)";
  m.ports = {inputPort("ball", ValueType::Vec2,
                       "ball (field frame) used when the keeper has not seen the ball itself",
                       std::string("{ball_pos}")),
             outputPort("target", ValueType::Pose2, "the pose the keeper walks to",
                        std::string("{goalkeeper_target}"))};
  m.params = {param("goalkeeper.depth", 0.3, 0.0, 1.5, "m",
                    "distance of the keeper's line from the goal line"),
              param("goalkeeper.max_lateral", 0.6, 0.0, 2.0, "m",
                    "largest |y| the keeper moves to on its line"),
              param("goalkeeper.prediction_time", 0.5, 0.0, 3.0, "s",
                    "how far ahead the ball filter predicts the ball")};
  r.addSkill<GoalkeeperPosition>(std::move(m));
}

}  // namespace libero::positioning
