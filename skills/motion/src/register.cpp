#include "motion_skills.hpp"

namespace libero::skills {

void registerMotionSkills(Registry& r) {
  registerWalkToPose(r);
  registerSimpleMotion(r);
  registerTurn(r);
  registerReactiveWalk(r);
  registerWalkToKickoff(r);
  registerHeadSkills(r);
  registerCheckAndStandUp(r);
}

}  // namespace libero::skills
