#pragma once
#include <libero/types.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libero {

// Game states of the RoboCup GameController.
enum class GameState : std::uint8_t { Initial, Ready, Set, Playing, Finished };
std::string_view toString(GameState s);

struct PerceivedRobot {
  int number = 0;  // player number (1-based), 0 if unknown
  Pose2 pose;      // field frame, estimated
  bool teammate = false;
  bool fallen = false;
  double age = 0;  // seconds since this observation
  // What a teammate said of itself in its last team message (docs/team.md); defaults when
  // the robot was only seen.
  std::string role;
  double timeToBall = 1e9;  // its own estimate, seconds
  bool passSignal = false;  // it asks the receiver to go to passTarget
  int passReceiver = 0;     // player number the pass is meant for
  Vec2 passTarget{0, 0};
};

// A teammate's ball observation from its team message, for the team ball (largest cluster,
// weights e^(-alpha d)).
struct TeamBallObservation {
  int number = 0;
  Vec2 ball{0, 0};      // field frame
  double distance = 0;  // the observer's distance to the ball when it saw it
  double age = 0;       // seconds since that sighting
};

// What one robot knows about the world this cycle, in field coordinates (metres, radians;
// origin at the centre, +x toward the opponent goal). The platform fills it in `sense`; the
// engine copies its scalar fields to the blackboard's world scope (docs/world.md lists the keys)
// and skills may read the whole struct through TickContext::world.
struct WorldModel {
  double time = 0;  // platform clock, seconds
  int team = 0;     // 0 or 1
  int number = 1;   // player number, 1-based

  Pose2 self;          // estimated own pose
  double selfStd = 0;  // position uncertainty (std dev, m)
  bool fallen = false;
  bool penalized = false;
  double penaltyRemaining = 0;

  bool ballSeen = false;    // seen by this robot this cycle
  double ballAge = 1e9;     // seconds since this robot last saw the ball
  Vec2 ballField{0, 0};     // last estimate, field frame
  Vec2 ballRelative{0, 0};  // last estimate, robot frame
  Vec2 ballVelocity{0, 0};  // field frame, estimated

  std::vector<PerceivedRobot> teammates;       // from perception and team messages
  std::vector<PerceivedRobot> opponents;       // as perceived
  std::vector<TeamBallObservation> teamBalls;  // teammates' ball sightings (team messages)

  GameState gameState = GameState::Initial;
  bool kickoffOwn = false;
  int scoreOwn = 0, scoreOpponent = 0;
  double timeLeft = 0;  // seconds left in the half
  int half = 1;

  // Field geometry, so skills need no separate configuration.
  double fieldLength = 9.0, fieldWidth = 6.0, goalWidth = 1.5, penaltyAreaLength = 1.65,
         penaltyAreaWidth = 4.0;
  Vec2 opponentGoal() const { return {fieldLength / 2, 0}; }
  Vec2 ownGoal() const { return {-fieldLength / 2, 0}; }

  std::vector<std::vector<std::uint8_t>> messages;  // team messages that arrived this cycle
};

}  // namespace libero
