#pragma once
// Parameters read by skills of more than one plugin: one spec each, so every manifest that
// declares the name agrees on its default, range and unit (docs/skills.md lists them).
#include <libero/manifest.hpp>

namespace libero::skills {

inline ParamSpec walkMaxSpeedParam() {
  return param("walk.max_speed", 0.35, 0.05, 0.5, "m/s",
               "largest walking speed the skills command");
}
inline ParamSpec walkMaxTurnParam() {
  return param("walk.max_turn", 1.5, 0.0, 6.0, "rad/s", "largest turn rate the skills command");
}
inline ParamSpec positionToleranceParam() {
  return param("walk.position_tolerance", 0.1, 0.01, 2.0, "m",
               "arrived when this close to the target");
}
inline ParamSpec angleToleranceParam() {
  return param("walk.angle_tolerance", 0.15, 0.01, 3.15, "rad",
               "facing when the heading error is below this");
}
inline ParamSpec ballKnownAgeParam() {
  return param("ball.known_age", 3.0, 0.0, 60.0, "s",
               "a ball sighting younger than this counts as known");
}
inline ParamSpec ballReachParam() {
  return param("ball.reach", 0.27, 0.2, 0.6, "m",
               "ball centre at most this far from the robot centre (and in front) can be kicked");
}
inline ParamSpec ballKickHalfWidthParam() {
  return param("ball.kick_half_width", 0.1, 0.01, 0.3, "m",
               "ball at most this far to the side counts as in front");
}
inline ParamSpec ballApproachSpeedParam() {
  return param("ball.approach_speed", 0.3, 0.0, 2.0, "m/s",
               "walking speed toward the ball (capped by walk.max_speed)");
}

}  // namespace libero::skills
