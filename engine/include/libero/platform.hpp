#pragma once
#include <libero/motion.hpp>
#include <libero/world.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace libero {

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
};

}  // namespace libero
