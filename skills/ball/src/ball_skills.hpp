#pragma once
// The skills of the `ball` plugin; each file registers its own.
#include <libero/registry.hpp>
#include <libero_skills/shared_params.hpp>

namespace libero::skills {

void registerBallSkills(Registry& registry);

void registerApproachBall(Registry& registry);
void registerAlignToKick(Registry& registry);
void registerKick(Registry& registry);
void registerDribble(Registry& registry);
void registerClearBall(Registry& registry);

ParamSpec kickLockTimeParam();
ParamSpec kickLockReleaseParam();
ParamSpec kickDistanceParam();
ParamSpec approachAngleToleranceParam();

}  // namespace libero::skills
