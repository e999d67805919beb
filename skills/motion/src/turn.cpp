// Turn: turns in place to a field heading; SUCCESS when facing it.
#include <libero_skills/geometry.hpp>

#include "motion_skills.hpp"

namespace libero::skills {
namespace {

class Turn final : public Skill {
 public:
  explicit Turn(NodeConfig& c)
      : Skill(c),
        angle_(c.input<double>("angle")),
        maxTurn_(c.param<double>("walk.max_turn")),
        angleTol_(c.param<double>("walk.angle_tolerance")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const double error = wrapAngle(angle_.get(ctx) - w.self.theta);
    if (std::abs(error) <= angleTol_.get(ctx)) {
      ctx.command().stop();
      return Status::Success;
    }
    ctx.command().setVelocity(0, 0, clampAbs(2.0 * error, maxTurn_.get(ctx)));
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }
  Input<double> angle_;
  Param<double> maxTurn_, angleTol_;
};

}  // namespace

void registerTurn(Registry& r) {
  NodeManifest m;
  m.id = "Turn";
  m.category = NodeCategory::Action;
  m.description = "Turns in place to a field heading; SUCCESS when facing it";
  m.ports = {inputPort("angle", ValueType::Double, "heading to face, field frame, rad")};
  m.params = {walkMaxTurnParam(), angleToleranceParam()};
  r.addSkill<Turn>(m);
}

}  // namespace libero::skills
