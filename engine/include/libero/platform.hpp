#pragma once
#include <libero/motion.hpp>
#include <libero/world.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace libero {

// Ground truth of a simulated match, for pictures and statistics. A real robot's platform has
// none (Platform::view returns false).
struct FieldView {
  struct Robot {
    int team = 0, number = 1;
    Pose2 pose;
    bool fallen = false, penalized = false;
  };
  struct Event {
    enum class Kind : std::uint8_t { Goal, Kick, Fall, Penalty, BallOut } kind = Kind::Kick;
    int team = 0,
        number = 0;  // who kicked / fell / was penalized; for a goal, the team that scored
  };
  double time = 0;
  GameState gameState = GameState::Initial;
  int half = 1;
  int score[2] = {0, 0};
  double timeLeft = 0;
  Vec2 ball{0, 0}, ballVelocity{0, 0};
  std::vector<Robot> robots;
  std::vector<Event> events;  // what happened during the last step
  double fieldLength = 9.0, fieldWidth = 6.0, goalWidth = 1.5, penaltyAreaLength = 1.65,
         penaltyAreaWidth = 4.0, centreCircleRadius = 0.75;
};

// What a platform plugin's factory gets to build one platform (see plugin.hpp). The platform's
// own settings are YAML: a file (`configPath`) or its text (`configText`, used when no path is
// given); both empty means the platform's defaults.
struct PlatformConfig {
  std::uint64_t seed = 1;                      // every random choice of the run derives from it
  std::string configPath;                      // the platform's settings file, or empty
  std::string configText;                      // the same settings as YAML text, or empty
  int teams = 2;                               // how many teams the platform drives
  int robotsPerTeam = 5;                       // robots per team
  std::map<std::string, std::string> options;  // free-form overrides (e.g. from the command line)
};

// A robot or simulator seen through one interface: it turns each robot into world input and
// executes motion commands. Platform adapters are plugins (platforms/<name>/); sim2d is the
// embedded default. The engine loop per cycle and robot: sense -> director and tuners -> tick
// the role's root -> act; then step() once for all robots.
class Platform {
 public:
  virtual ~Platform() = default;

  struct RobotId {
    int team = 0;
    int number = 1;  // 1-based
  };
  // The robots this platform drives, in a fixed order.
  virtual std::vector<RobotId> robots() const = 0;
  // Seconds between cycles (1/30 for sim2d).
  virtual double period() const = 0;
  // The platform clock, seconds.
  virtual double time() const = 0;

  virtual void sense(const RobotId& robot, WorldModel& out) = 0;
  virtual void act(const RobotId& robot, const MotionCommand& command) = 0;
  // Broadcasts a team message from this robot to its teammates (delivery may be delayed or lost).
  virtual void send(const RobotId& robot, const std::vector<std::uint8_t>& message) = 0;
  // Advances to the next cycle (a simulator steps its physics; a robot waits for its next frame).
  virtual void step() = 0;
  // True when the match is over (the game controller reached Finished).
  virtual bool finished() const = 0;
  // Ground truth for pictures and statistics; false when the platform has none.
  virtual bool view(FieldView& out) const {
    (void)out;
    return false;
  }
};

}  // namespace libero
