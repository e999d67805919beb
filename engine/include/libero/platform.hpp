#pragma once
#include <libero/motion.hpp>
#include <libero/world.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libero {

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
