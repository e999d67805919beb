#pragma once
// Configuration of the sim2d simulator: every tunable number with an SPL-like default.
// Units: metres, seconds, radians, metres per second. See docs/sim2d.md for the key list.
#include <libero/types.hpp>

#include <array>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace libero::sim2d {

// The maximum team size the simulator supports (SPL plays 7 v 7 at most).
inline constexpr int kMaxRobotsPerTeam = 7;

struct FieldConfig {
  double length = 9.0;     // between the goal lines
  double width = 6.0;      // between the touch lines
  double border = 0.7;     // carpet beyond the lines; robots cannot leave it
  double goalWidth = 1.5;  // inner distance between the posts
  double goalDepth = 0.5;
  double goalPostRadius = 0.05;
  double penaltyAreaLength = 1.65;
  double penaltyAreaWidth = 4.0;
  double goalAreaLength = 0.6;
  double goalAreaWidth = 2.2;
  double centreCircleRadius = 0.75;
  double penaltyMarkDistance = 1.3;  // from the goal line
};

struct RobotConfig {
  double radius = 0.15;                                        // a robot is a disc for collisions
  double maxForward = 0.35, maxBackward = 0.2, maxSide = 0.2;  // m/s, robot frame
  double maxTurn = 1.5;                                        // rad/s
  double accel = 0.6;      // m/s^2, limit on the change of the walk velocity
  double turnAccel = 4.0;  // rad/s^2
  double getUpTime = 4.0;  // s during which a robot getting up cannot move
  // A new contact between two robots makes each fall with probability
  // clamp(fallProbPerSpeed * (relativeSpeed - fallSpeedThreshold), 0, fallProbMax).
  double fallProbPerSpeed = 1.2;
  double fallSpeedThreshold = 0.05;
  double fallProbMax = 0.9;
  double headMaxYaw = 2.08;  // NAO head yaw range
  double headSpeed = 6.0;    // rad/s
  // WalkTo controller: proportional gains and the distance below which it walks
  // omnidirectionally (facing the target heading) instead of turning toward the target.
  double walkSpeedGain = 1.5;
  double walkTurnGain = 2.0;
  double walkOmniDistance = 0.5;
  // Goalkeeper blocks: the robot goes down and covers a segment to the side.
  double blockReach = 0.4;
  double blockDuration = 1.0;  // s the block covers the segment; afterwards it lies fallen
};

struct BallConfig {
  double radius = 0.05;
  double deceleration = 0.4;     // m/s^2, constant rolling friction
  double postRestitution = 0.5;  // normal speed kept after bouncing off a post
  double robotRestitution = 0.3;
};

struct KickConfig {
  double maxSpeed = 2.5;    // ball speed of a strength-1 kick (about 7.8 m of roll)
  double reach = 0.35;      // ball centre at most this far in front of the robot centre
  double halfWidth = 0.15;  // and at most this far to the side
  double duration = 0.5;    // s the robot stands still while kicking
  // Direction noise std dev = directionNoiseBase + directionNoisePerRad * |misalignment|,
  // misalignment = kick direction - robot heading.
  double directionNoiseBase = 0.05;
  double directionNoisePerRad = 0.3;
  double speedNoise = 0.1;  // relative std dev of the kick speed
};

struct PerceptionConfig {
  bool enabled = true;
  double fovHalfAngle = 0.53;  // NAO camera: about 61 degrees horizontal
  bool occlusion = true;       // robots hide what is behind them
  // Detection probability: detectProbNear up to detectFullRange, then linear down to
  // detectProbFar at the maximum range, zero beyond.
  double ballMaxRange = 6.0;
  double robotMaxRange = 5.0;
  double detectFullRange = 2.0;
  double detectProbNear = 0.95;
  double detectProbFar = 0.3;
  // Position noise std dev (each axis, robot frame) = noiseBase + noisePerMetre * distance.
  double noiseBase = 0.02;
  double noisePerMetre = 0.04;
  double robotHeadingNoise = 0.3;  // std dev of a seen robot's heading
  // Localisation error: a correlated (first-order Gauss-Markov) process per robot with these
  // stationary std devs and correlation time.
  double locStdXY = 0.05;
  double locStdTheta = 0.03;
  double locCorrelationTime = 2.0;
  // Teammates not seen are reported from their own pose estimate (as if from team messages).
  bool teammatesFromTeam = true;
};

// Goalkeeper, striker, two midfielders, defenders (team 0, attacking +x). Defined out of line:
// GCC 12 reports a false maybe-uninitialized for an initializer list of Pose2 here.
std::vector<Pose2> defaultKickoffPoses();

struct GameConfig {
  double initialDuration = 1.0;         // Initial -> Ready after this time
  double readyDuration = 15.0;          // Ready -> Set at the latest after this time
  bool readyEndsWhenPositioned = true;  // or earlier when all robots are at their poses
  double readyTolerance = 0.3;          // m: "at its kick-off pose"
  double setDuration = 3.0;
  double halfDuration = 600.0;  // playing time per half
  double penaltyDuration = 30.0;
  bool leavingFieldPenalty = true;  // automatic rule: centre beyond a line by the margin
  double leavingFieldMargin = 0.3;
  bool startInKickoffPositions = false;  // else robots start at the touch line
  int firstKickoffTeam = 0;
  // Kick-off poses of team 0 (attacking +x), one per robot number; team 1 is mirrored
  // through the centre. The kick-off team's robot 1 (robot 0 if alone) takes kickoffStriker.
  std::vector<Pose2> kickoffPoses = defaultKickoffPoses();
  Pose2 kickoffStriker{-0.5, 0, 0};
};

struct TeamChannelConfig {
  double delay = 0.1;  // s from send to delivery
  double loss = 0.05;  // probability that one recipient does not get a message
  int maxBytes = 128;  // SPL message size limit; bigger messages are refused
};

struct SimConfig {
  double rate = 30.0;               // steps per second
  std::array<int, 2> robots{5, 5};  // team sizes, 1..kMaxRobotsPerTeam
  FieldConfig field;
  RobotConfig robot;
  BallConfig ball;
  KickConfig kick;
  PerceptionConfig perception;
  GameConfig game;
  TeamChannelConfig teamChannel;
};

// Reads a configuration; keys not given keep their defaults. Unknown keys, wrong types and
// out-of-range values throw std::runtime_error naming the key and its 1-based line/column.
SimConfig loadSimConfig(const YAML::Node& root);
SimConfig loadSimConfigFile(const std::string& path);

// Checks the cross-field consistency of a configuration (throws std::runtime_error).
void validate(const SimConfig& config);

}  // namespace libero::sim2d
