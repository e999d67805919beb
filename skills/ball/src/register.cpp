#include "ball_skills.hpp"

namespace libero::skills {

ParamSpec kickLockTimeParam() {
  return param("ball.kick_lock_time", 1.0, 0.0, 5.0, "s", "a started kick is enforced this long");
}
ParamSpec kickLockReleaseParam() {
  return param("ball.kick_lock_release", 1.0, 0.3, 5.0, "m",
               "the kick lock releases early once the ball is farther than this");
}
ParamSpec kickDistanceParam() {
  return param("ball.kick_distance", 0.23, 0.2, 0.5, "m",
               "where the approach stops: ball centre this far in front of the robot centre");
}
ParamSpec approachAngleToleranceParam() {
  return param("ball.approach_angle_tolerance", 0.3, 0.01, 3.15, "rad",
               "approach done when the heading is this close to the kick direction");
}

void registerBallSkills(Registry& r) {
  registerApproachBall(r);
  registerAlignToKick(r);
  registerKick(r);
  registerDribble(r);
  registerClearBall(r);
}

}  // namespace libero::skills
