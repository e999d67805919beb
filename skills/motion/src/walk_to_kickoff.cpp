// WalkToKickoff: walk to the own kick-off pose during Ready. The poses are those of sim2d's
// defaults, so the simulator's "all positioned" rule ends Ready early: goalkeeper (1) in the
// goal, the others spread in the own half; with the own kick-off, number 2 takes the centre.
#include "motion_skills.hpp"
#include "pose_walker.hpp"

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
  explicit WalkToKickoff(NodeConfig& c) : Skill(c), walker_(c) {}

 private:
  Status onStart(TickContext& ctx) override { return onRunning(ctx); }
  Status onRunning(TickContext& ctx) override {
    const WorldModel& w = requireWorld(ctx, info());
    return walker_.step(ctx, w, kickoffPose(w));
  }
  void onHalted(TickContext& ctx) override { stopIfUncommanded(ctx); }
  PoseWalker walker_;
};

}  // namespace

void registerWalkToKickoff(Registry& r) {
  NodeManifest m;
  m.id = "WalkToKickoff";
  m.category = NodeCategory::Action;
  m.description =
      "Walks to the own number's kick-off pose (goalkeeper in goal, others spread in the own half; "
      "number 2 at the centre with the own kick-off); SUCCESS there";
  m.params = PoseWalker::params();
  r.addSkill<WalkToKickoff>(m);
}

}  // namespace libero::skills
