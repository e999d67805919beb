#pragma once
// The skills of the `motion` plugin; each file registers its own.
#include <libero/registry.hpp>
#include <libero_skills/shared_params.hpp>

namespace libero::skills {

void registerMotionSkills(Registry& registry);

void registerWalkToPose(Registry& registry);
void registerSimpleMotion(Registry& registry);  // SetVelocity, Stop, Stand
void registerTurn(Registry& registry);
void registerReactiveWalk(Registry& registry);
void registerWalkToKickoff(Registry& registry);
void registerHeadSkills(Registry& registry);  // LookAtBall, ScanForBall
void registerCheckAndStandUp(Registry& registry);

}  // namespace libero::skills
