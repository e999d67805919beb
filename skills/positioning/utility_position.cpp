// UtilityPosition: off-the-ball positioning by grid utility (Inha-United's Cooperative Play).
// Every tick scores the field grid and walks to the best cell; the previous target is kept
// until another cell beats it by positioning.hysteresis, so the target does not jitter.
#include "skill_support.hpp"
#include "utility_params.hpp"

namespace libero::positioning {

namespace {

class UtilityPosition final : public Skill {
 public:
  explicit UtilityPosition(NodeConfig& c)
      : Skill(c),
        ball_(c.input<Vec2>("ball")),
        target_(c.output<Vec2>("target")),
        utility_(c),
        hysteresis_(c.param<double>("positioning.hysteresis")) {}

 private:
  Status onStart(TickContext& ctx) override {
    haveTarget_ = false;
    return onRunning(ctx);
  }
  Status onRunning(TickContext& ctx) override {
    if (!haveWorld(ctx, info())) return Status::Failure;
    const WorldModel& w = *ctx.world;
    const Vec2 ball = ball_.getOr(ctx, w.ballField);
    field_.prepare(w, ball, utility_.weights(ctx));
    const FieldUtility::Best best = field_.bestOnGrid(utility_.step.get(ctx));
    if (!haveTarget_ || best.utility > field_.value(current_) + hysteresis_.get(ctx)) {
      current_ = best.position;
      haveTarget_ = true;
    }
    target_.set(ctx, current_);
    ctx.command().walkTo(poseFacing(current_, ball, w.self.theta));
    return Status::Running;
  }

  Input<Vec2> ball_;
  Output<Vec2> target_;
  UtilityParams utility_;
  Param<double> hysteresis_;
  FieldUtility field_;
  Vec2 current_{0, 0};
  bool haveTarget_ = false;
};

}  // namespace

void registerUtilityPosition(Registry& r) {
  NodeManifest m;
  m.id = "UtilityPosition";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to the field cell of highest utility (shooting reliability, open space, occlusion, "
      "safety) with hysteresis; faces the ball (RUNNING)";
  m.ports = {
      inputPort("ball", ValueType::Vec2, "the ball, field frame", std::string("{ball_pos}")),
      outputPort("target", ValueType::Vec2, "the chosen cell", std::string("{position_target}"))};
  m.params = utilityParamSpecs();
  m.params.push_back(param("positioning.hysteresis", 0.1, 0.0, 2.0, "",
                           "a new cell must beat the current target's utility by this much"));
  r.addSkill<UtilityPosition>(std::move(m));
}

}  // namespace libero::positioning
