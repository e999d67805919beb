#pragma once
// What the ball skills share: the walk behind the ball, the "ball in front" test and the kick
// lock.
#include <libero_skills/ball_estimate.hpp>
#include <libero_skills/walk_control.hpp>

#include <libero/status.hpp>

namespace libero::skills {

// The ball is in front of the robot, within `reach` and `halfWidth` to the side.
inline bool ballInFront(const BallEstimate& b, double reach, double halfWidth) {
  return b.relative.x() > 0 && b.distance() <= reach && std::abs(b.relative.y()) <= halfWidth;
}

// A walk that ends `standOff` behind the ball on the line target -> ball (a negative standOff
// aims beyond the ball: walking through it dribbles it). Far from the ball the robot turns
// toward the ball (P-control on the ball direction); close behind it, toward the kick direction.
inline Twist approachTwist(const Pose2& self, const BallEstimate& b, const Vec2& target,
                           double standOff, double speed, double maxTurn) {
  const Vec2 waypoint = behindBallWaypoint(self.position(), b.field, target, standOff);
  const Vec2 toWaypoint = waypoint - self.position();
  const double toBall = b.distance();
  const double kickHeading = angleOf(target - b.field);
  // Face the ball while far from it or while circling it (so the camera keeps it in view);
  // face the kick direction once close behind it.
  const Vec2 fromBall = self.position() - b.field;
  const double offBehind = std::abs(wrapAngle(kickHeading + kPi - angleOf(fromBall)));
  const double far = std::max(std::clamp((toBall - 0.5) / 0.5, 0.0, 1.0),
                              std::clamp((offBehind - 0.35) / 0.5, 0.0, 1.0));
  const double ballHeading = self.theta + angleOf(b.relative);
  const double heading = kickHeading + far * wrapAngle(ballHeading - kickHeading);
  const double headingError = wrapAngle(heading - self.theta);
  Twist t;
  t.omega = clampAbs(2.0 * headingError, maxTurn);
  const double dist = toWaypoint.norm();
  if (dist > 1e-6) {
    const double slow =
        far > 0 ? std::max(0.3, std::cos(std::min(std::abs(headingError), kPi / 2))) : 1.0;
    const Vec2 v = rotateToRobot(self, toWaypoint / dist) * (std::min(speed, 1.5 * dist) * slow);
    t.vx = v.x();
    t.vy = v.y();
  }
  return t;
}

// The kick lock (Inha-United): once a kick has started it is enforced for `lockTime` seconds
// (the kick command is repeated, the direction latched at the start), so a ball that moves a
// little or a pose estimate that jitters does not make the robot chatter between kicking and
// re-aligning. It releases early only when the ball is farther than `release`: it has been
// kicked (or taken away), and holding on would waste time.
class KickLock {
 public:
  void start(double time, double direction, double strength) {
    start_ = time;
    direction_ = direction;
    strength_ = strength;
    active_ = true;
  }
  bool active() const { return active_; }
  void cancel() { active_ = false; }
  // RUNNING while locked (the kick command is issued), SUCCESS once released.
  Status update(double time, double ballDistance, double lockTime, double release,
                MotionCommand& cmd) {
    if (!active_) return Status::Success;
    if (time - start_ >= lockTime || ballDistance > release) {
      active_ = false;
      cmd.stop();
      return Status::Success;
    }
    cmd.kick(direction_, strength_);
    return Status::Running;
  }

 private:
  double start_ = 0, direction_ = 0, strength_ = 0;
  bool active_ = false;
};

}  // namespace libero::skills
