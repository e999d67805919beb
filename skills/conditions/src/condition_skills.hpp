#pragma once
// The skills of the `conditions` plugin; each file registers its own.
#include <libero/registry.hpp>
#include <libero_skills/ball_estimate.hpp>
#include <libero_skills/shared_params.hpp>

namespace libero::skills {

void registerConditionSkills(Registry& registry);

void registerBallConditions(Registry& registry);   // BallSeen, BallKnown, BallNear, HasBall,
                                                   // InShootingRange, BallInOwnHalf
void registerStateConditions(Registry& registry);  // Fallen, Penalized, GameStateIs
void registerTeamConditions(Registry& registry);   // LeadsAttack, OpponentHasBall

inline Status fromBool(bool b) { return b ? Status::Success : Status::Failure; }

// A condition manifest: category Condition, SUCCESS/FAILURE.
NodeManifest conditionManifest(std::string id, std::string description,
                               std::vector<PortSpec> ports = {},
                               std::vector<ParamSpec> params = {});

}  // namespace libero::skills
