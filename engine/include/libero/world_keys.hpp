#pragma once
#include <libero/blackboard.hpp>
#include <libero/world.hpp>

namespace libero {

// The world-scope blackboard entries every robot has, written from its WorldModel at the start
// of each tick (docs/world.md lists them with units). Scalars, so that conditions in Lua read
// them directly: `ball_distance < 0.5 and not penalized`.
struct WorldSlots {
  SlotId time, selfPose, selfX, selfY, selfTheta, selfStd, fallen, penalized, penaltyRemaining;
  SlotId ballSeen, ballAge, ballKnown, ballPos, ballX, ballY, ballRel, ballDistance, ballAngle;
  SlotId gameState, playing, kickoffOwn, scoreOwn, scoreOpponent, scoreDiff, timeLeft, half;
  SlotId teammatesActive, opponentsSeen, number;
};

// Declares the world keys in the schema (idempotent) and returns their slots.
WorldSlots declareWorldKeys(BlackboardSchema& schema);
// Copies the world model's scalars into the blackboard (no allocation after the first call).
void writeWorld(Blackboard& bb, const WorldSlots& slots, const WorldModel& world);

// How long a ball sighting counts as "known" (seconds): ball_known = ball_age < this.
inline constexpr double kBallKnownAge = 3.0;

}  // namespace libero
