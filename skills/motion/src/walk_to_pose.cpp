// WalkToPose: P-controlled walk to a field pose; SUCCESS within the tolerances.
#include "motion_skills.hpp"
#include "pose_walker.hpp"

namespace libero::skills {
namespace {

class WalkToPose final : public Skill {
 public:
  explicit WalkToPose(NodeConfig& c) : Skill(c), target_(c.input<Pose2>("target")), walker_(c) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    const Pose2& target = target_.get(ctx);
    return walker_.step(ctx, w, target);
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }

  Input<Pose2> target_;
  PoseWalker walker_;
};

}  // namespace

void registerWalkToPose(Registry& r) {
  NodeManifest m;
  m.id = "WalkToPose";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to a field pose (P-control, omnidirectional near it); SUCCESS within the tolerances";
  m.ports = {inputPort("target", ValueType::Pose2, "pose to reach, field frame (x;y;theta)")};
  m.params = PoseWalker::params();
  r.addSkill<WalkToPose>(m);
}

}  // namespace libero::skills
