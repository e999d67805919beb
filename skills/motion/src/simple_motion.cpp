// SetVelocity, Stop and Stand: one motion command each.
#include <libero_skills/geometry.hpp>

#include "motion_skills.hpp"

namespace libero::skills {
namespace {

// Walks at a fixed robot-frame velocity; RUNNING until halted (then it stops the robot).
class SetVelocity final : public Skill {
 public:
  explicit SetVelocity(NodeConfig& c)
      : Skill(c),
        vx_(c.input<double>("vx")),
        vy_(c.input<double>("vy")),
        omega_(c.input<double>("omega")) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    requireWorld(ctx, info());
    ctx.command().setVelocity(vx_.get(ctx), vy_.get(ctx), omega_.get(ctx));
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }
  Input<double> vx_, vy_, omega_;
};

class Stop final : public SyncSkill {
 public:
  explicit Stop(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext& ctx) override {
    requireWorld(ctx, info());
    ctx.command().stop();
    return Status::Success;
  }
};

class Stand final : public SyncSkill {
 public:
  explicit Stand(NodeConfig& c) : SyncSkill(c) {}

 private:
  Status evaluate(TickContext& ctx) override {
    requireWorld(ctx, info());
    ctx.command().specialMotion(SpecialMotion::Stand);
    return Status::Success;
  }
};

}  // namespace

void registerSimpleMotion(Registry& r) {
  NodeManifest v;
  v.id = "SetVelocity";
  v.category = NodeCategory::Action;
  v.description = "Walks at a robot-frame velocity; RUNNING until halted, then stops";
  v.ports = {inputPort("vx", ValueType::Double, "forward speed, m/s", std::string("0")),
             inputPort("vy", ValueType::Double, "sideways speed (left +), m/s", std::string("0")),
             inputPort("omega", ValueType::Double, "turn rate (counter-clockwise +), rad/s",
                       std::string("0"))};
  r.addSkill<SetVelocity>(v);

  NodeManifest s;
  s.id = "Stop";
  s.category = NodeCategory::Action;
  s.description = "Commands zero walking velocity; SUCCESS";
  r.addSkill<Stop>(s);

  NodeManifest st;
  st.id = "Stand";
  st.category = NodeCategory::Action;
  st.description = "Commands the special Stand motion; SUCCESS";
  r.addSkill<Stand>(st);
}

}  // namespace libero::skills
