#pragma once
// What one robot knows after a cycle: noisy, limited, possibly stale. Only this (not the
// WorldState) should feed a robot's behaviour.
#include <sim2d/world.hpp>

#include <limits>
#include <vector>

namespace libero::sim2d {

struct PerceivedRobot {
  enum class Source : std::uint8_t { Seen, Team };
  Source source = Source::Seen;
  bool teammate = false;
  int number = 0;       // jersey number (a simplification: always readable)
  Pose2 pose;           // field-frame estimate
  Vec2 relative{0, 0};  // robot frame, relative to the observer's believed pose
  bool fallen = false;
};

struct Perception {
  // Self
  Pose2 pose;            // believed own pose = true pose + localisation error
  double poseStdXY = 0;  // std dev of the localisation error (x and y each)
  double poseStdTheta = 0;
  bool fallen = false;
  bool gettingUp = false;
  bool penalized = false;
  double penaltyRemaining = 0;
  double headYaw = 0;

  // Ball
  bool ballSeen = false;    // detected this cycle
  Vec2 ballRelative{0, 0};  // measured, robot frame (valid if ballSeen)
  Vec2 ballField{0, 0};     // believed pose + measurement (valid if ballSeen)
  double ballAge = std::numeric_limits<double>::infinity();  // s since last sighting
  Vec2 lastBallField{0, 0};     // last sighting in the field frame (if ballAge finite)
  Vec2 lastBallRelative{0, 0};  // that position relative to the current believed pose

  // Other robots: seen this cycle, plus unseen teammates from the team (if configured)
  std::vector<PerceivedRobot> robots;

  // Game
  GameState game = GameState::Initial;
  int team = 0;
  int number = 0;
  int kickoffTeam = 0;
  bool ownKickoff = false;
  int scoreOwn = 0, scoreOpponent = 0;
  int half = 1;
  double halfTimeLeft = 0;
  double time = 0;  // the sim clock
};

}  // namespace libero::sim2d
