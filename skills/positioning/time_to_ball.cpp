// TimeToBall: the robot's own estimate of how long it needs to reach the ball: walking at
// walk.max_speed plus turning toward it at walk.turn_speed. Sent in team messages; the dynamic
// striker is the robot with the smallest one.
#include "skill_support.hpp"

#include <libero_skills/shared_params.hpp>

namespace libero::positioning {

namespace {

class TimeToBall final : public SyncSkill {
 public:
  explicit TimeToBall(NodeConfig& c)
      : SyncSkill(c),
        ball_(c.input<Vec2>("ball")),
        seconds_(c.output<double>("seconds")),
        speed_(c.param<double>("walk.max_speed")),
        turnSpeed_(c.param<double>("walk.turn_speed")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const Pose2& self = ctx.world->self;
    const Vec2 d = ball_.getOr(ctx, ctx.world->ballField) - self.position();
    const double turn =
        d.squaredNorm() < 1e-12
            ? 0.0
            : std::abs(std::remainder(std::atan2(d.y(), d.x()) - self.theta, 2 * M_PI));
    seconds_.set(ctx, d.norm() / speed_.get(ctx) + turn / turnSpeed_.get(ctx));
    return Status::Success;
  }

  Input<Vec2> ball_;
  Output<double> seconds_;
  Param<double> speed_, turnSpeed_;
};

}  // namespace

void registerTimeToBall(Registry& r) {
  NodeManifest m;
  m.id = "TimeToBall";
  m.category = NodeCategory::Action;
  m.description = "Estimates the seconds to reach the ball: distance / walk.max_speed + turn time";
  m.ports = {inputPort("ball", ValueType::Vec2, "the ball, field frame", std::string("{ball_pos}")),
             outputPort("seconds", ValueType::Double, "estimated time to the ball, s",
                        std::string("{time_to_ball}"))};
  m.params = {skills::walkMaxSpeedParam(),
              param("walk.turn_speed", 1.0, 0.1, 3.0, "rad/s", "turning speed on the spot")};
  r.addSkill<TimeToBall>(std::move(m));
}

}  // namespace libero::positioning
