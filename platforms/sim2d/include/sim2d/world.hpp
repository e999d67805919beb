#pragma once
// Ground truth of a sim2d run: what a renderer draws and what match statistics count.
// Field frame: origin at the centre spot, x toward the goal team 0 attacks (x = +length/2),
// y to the left of x, angles counter-clockwise from +x; metres, seconds, radians.
#include <libero/motion.hpp>
#include <libero/types.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace libero::sim2d {

enum class GameState : std::uint8_t { Initial, Ready, Set, Playing, Finished };
const char* toString(GameState s);

// +1 for team 0 (attacks +x), -1 for team 1.
constexpr double attackSign(int team) { return team == 0 ? 1.0 : -1.0; }

struct RobotState {
  int team = 0;
  int number = 0;  // index inside the team, 0-based
  Pose2 pose;
  Vec2 velocity{0, 0};       // walk velocity, robot frame (x forward, y left)
  Vec2 fieldVelocity{0, 0};  // the same in the field frame
  double turnRate = 0;
  double headYaw = 0, headPitch = 0;
  bool fallen = false;
  double getUpRemaining = 0;  // > 0 while getting up (still fallen)
  double kickRemaining = 0;   // > 0 while a kick is executed
  double blockRemaining = 0;  // > 0 while a goalkeeper block covers its segment
  int blockSide = 0;          // +1 left, -1 right, 0 centre (both sides, half reach)
  bool penalized = false;
  double penaltyRemaining = 0;
  MotionCommand command;  // the command in force (last set)

  // Takes part in physics (collisions, ball contacts) and sees.
  bool active() const { return !penalized; }
  // May walk this cycle (game state aside).
  bool canWalk() const { return !penalized && !fallen && kickRemaining <= 0; }
};

struct BallState {
  Vec2 position{0, 0};
  Vec2 velocity{0, 0};
  int lastTouchTeam = -1;  // -1 before the first touch
  int lastTouchRobot = -1;
};

struct TeamStats {
  int goals = 0, kicks = 0, falls = 0, penalties = 0, outOfField = 0, collisions = 0;
};

enum class EventType : std::uint8_t {
  Goal,         // team = scoring team (the team attacking that goal, also for own goals)
  Kick,         // team, robot
  Fall,         // team, robot; detail: 0 collision, 1 knocked down by API, 2 block dive
  GetUp,        // team, robot: get-up completed
  Penalty,      // team, robot; detail: 0 manual (API), 1 leaving the field
  PenaltyEnd,   // team, robot returned
  OutOfField,   // team = last touch; detail: 0 touch line, 1 goal kick, 2 corner
  Collision,    // team, robot and detail = other robot's team * 16 + number
  StateChange,  // detail = new GameState
};

struct Event {
  EventType type;
  int team = -1;
  int robot = -1;
  int detail = 0;
  double time = 0;
  Vec2 position{0, 0};
};

struct WorldState {
  double time = 0;         // sim clock, s since construction
  std::uint64_t step = 0;  // steps done
  GameState game = GameState::Initial;
  double stateTime = 0;     // s in the current game state
  int half = 1;             // 1 or 2
  double halfTimeLeft = 0;  // playing time left in this half (runs only in Playing)
  int kickoffTeam = 0;      // the team that kicks off (or kicked off) this ready/set/playing
  std::array<int, 2> score{0, 0};
  std::array<int, 2> teamSize{0, 0};
  std::array<TeamStats, 2> stats;
  std::vector<RobotState> robots;  // team 0 robots first, then team 1
  BallState ball;
  std::vector<Event> events;  // what happened during the last step

  const RobotState& robot(int team, int number) const {
    return robots[static_cast<std::size_t>(team == 0 ? number : teamSize[0] + number)];
  }
};

}  // namespace libero::sim2d
