#include "skill_support.hpp"

namespace libero::positioning {

void registerPositioningSkills(Registry& r) {
  registerGoalkeeperPosition(r);
  registerDefenderPosition(r);
  registerUtilityPosition(r);
  registerSelectPassTarget(r);
  registerTeamBall(r);
  registerTimeToBall(r);
}

}  // namespace libero::positioning
