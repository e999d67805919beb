// CheckAndStandUp: the safety guard. While the robot lies on the ground it commands GetUp and
// returns RUNNING; standing, it returns SUCCESS at once and commands nothing.
//
// Use it as the first child of a ReactiveSequence that guards the whole behaviour:
//
//   <ReactiveSequence>
//     <CheckAndStandUp/>
//     <SubTree ID="Play"/>
//   </ReactiveSequence>
//
// Every tick the guard is evaluated first. Standing: SUCCESS, and the rest runs. Fallen:
// RUNNING, so the ReactiveSequence halts whatever else was running (its halt stops the walk)
// and the GetUp command is the only body command of that tick. Once up, the guard succeeds
// and the play subtree starts again from its beginning (its decisions are re-made with the
// new pose, which is what the 2012 NAO project's "fallen overrides everything" asks for).
#include <libero_skills/geometry.hpp>

#include "motion_skills.hpp"

namespace libero::skills {
namespace {

class CheckAndStandUp final : public Skill {
 public:
  explicit CheckAndStandUp(NodeConfig& c) : Skill(c) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    if (!w.fallen) return Status::Success;
    ctx.command().specialMotion(SpecialMotion::GetUp);
    return Status::Running;
  }
};

}  // namespace

void registerCheckAndStandUp(Registry& r) {
  NodeManifest m;
  m.id = "CheckAndStandUp";
  m.category = NodeCategory::Action;
  m.description =
      "Safety guard: fallen -> commands GetUp, RUNNING until up; standing -> SUCCESS. First child "
      "of a "
      "ReactiveSequence guarding the behaviour";
  r.addSkill<CheckAndStandUp>(m);
}

}  // namespace libero::skills
