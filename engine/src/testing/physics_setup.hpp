#pragma once
// The initial situation of a scenario (`world:`), and what a physics backend gets to build the
// world from it. Own side: +x toward the opponent goal; the tested robot is team 0.
#include <libero/scenario.hpp>
#include <libero/types.hpp>
#include <libero/world.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace libero::testing {

// A partial world: what `world:` or one `script:` step sets. Absent fields stay as they are.
struct WorldPatch {
  std::optional<Pose2> self;
  std::optional<Vec2> ball, ballVelocity;
  std::optional<Vec2> teamBall;  // a teammate's sighting, fresh every cycle
  std::optional<bool> ballSeen;
  std::optional<std::vector<Pose2>> teammates, opponents;
  std::optional<GameState> gameState;
  std::optional<int> scoreOwn, scoreOpponent;
  std::optional<double> timeLeft;
  std::optional<bool> penalized, fallen, kickoffOwn;
  std::optional<int> half;
  bool empty() const {
    return !self && !ball && !ballVelocity && !teamBall && !ballSeen && !teammates && !opponents &&
           !gameState && !scoreOwn && !scoreOpponent && !timeLeft && !penalized && !fallen &&
           !kickoffOwn && !half;
  }
};

// How the other robots move under physics: `still` (they stand where placed) or `simple`
// (each walks to the ball and kicks it toward the goal its team attacks).
enum class Others : std::uint8_t { Still, Simple };

struct PhysicsSetup {
  int number = 1;  // the tested robot's player number (team 0)
  WorldPatch world;
  Others others = Others::Still;
  std::uint64_t seed = 1;
  double penaltySeconds = 30;  // how long `penalized: true` lasts
};

// Applies a patch to a world model (scripted mode), keeping the derived fields consistent.
void applyPatch(const WorldPatch& patch, WorldModel& world);
// Recomputes what follows from the pose and the ball (relative ball position) and advances
// ages and clocks by dt (ball age when unseen, time left while playing, penalty time).
void advanceScriptedWorld(WorldModel& world, double time, double dt);

}  // namespace libero::testing
