#pragma once
// The walking controllers the skills share: a P-controller to a pose, and the path point
// that brings a robot behind the ball without pushing it the wrong way.
#include <libero_skills/geometry.hpp>

namespace libero::skills {

struct Twist {
  double vx = 0, vy = 0, omega = 0;  // robot frame, m/s and rad/s
};

struct WalkLimits {
  double maxSpeed = 0.35;  // m/s, translation (norm)
  double maxTurn = 1.5;    // rad/s
  double speedGain = 1.5;  // 1/s: speed = gain * distance near the target
  double turnGain = 2.0;   // 1/s
};

// Far from the target the robot faces the way it walks; within `omniDistance` it walks
// omnidirectionally while turning to the target heading; between, the heading blends.
inline Twist walkToPose(const Pose2& self, const Pose2& target, const WalkLimits& lim,
                        double omniDistance = 0.5) {
  const Vec2 d = target.position() - self.position();
  const double dist = d.norm();
  const double far = std::clamp((dist - omniDistance) / omniDistance, 0.0, 1.0);
  const double walkHeading = dist > 1e-6 ? angleOf(d) : target.theta;
  const double heading =
      target.theta + far * wrapAngle(walkHeading - target.theta);  // blend on the circle
  const double headingError = wrapAngle(heading - self.theta);
  Twist t;
  t.omega = clampAbs(lim.turnGain * headingError, lim.maxTurn);
  if (dist > 1e-6) {
    Vec2 local = rotateToRobot(self, d) / dist;
    // While badly turned away from the walking direction, mostly turn first.
    const double slow =
        far > 0 ? std::max(0.2, std::cos(std::min(std::abs(headingError), kPi / 2))) : 1.0;
    const double speed = std::min(lim.maxSpeed, lim.speedGain * dist) * slow;
    local *= speed;
    t.vx = local.x();
    t.vy = local.y();
  }
  return t;
}

// The point to walk to so as to end `standOff` behind the ball on the line target -> ball.
// A robot not yet behind the ball circles it at `orbitRadius`, advancing at most
// `orbitStep` rad per call, instead of walking through it.
inline Vec2 behindBallWaypoint(const Vec2& self, const Vec2& ball, const Vec2& target,
                               double standOff, double orbitRadius = 0.45, double orbitStep = 0.9) {
  Vec2 u = target - ball;
  u = u.norm() > 1e-6 ? Vec2(u / u.norm()) : Vec2(1, 0);
  const Vec2 fromBall = self - ball;
  const double behindAngle = angleOf(-u);
  const double selfAngle = fromBall.norm() > 1e-6 ? angleOf(fromBall) : behindAngle;
  const double off = wrapAngle(behindAngle - selfAngle);
  if (std::abs(off) < 0.35) return ball - u * standOff;  // behind: straight in
  const double radius = std::max(orbitRadius, std::min(fromBall.norm(), 1.0));
  return ball + radius * unitVector(selfAngle + clampAbs(off, orbitStep));
}

}  // namespace libero::skills
