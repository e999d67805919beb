// Ball: rolling with constant deceleration, contacts with robots and goal posts, goals and
// out-of-field placement.
#include <sim2d/sim.hpp>

#include <algorithm>
#include <cmath>

namespace libero::sim2d {

namespace {

// Resolves a ball (p, v, radius rb) against a disc at q (radius rq) moving with vq: the ball is
// pushed to contact and its relative normal velocity reflected with restitution e.
bool bounce(Vec2& p, Vec2& v, double rb, const Vec2& q, double rq, const Vec2& vq, double e) {
  const Vec2 d = p - q;
  const double minD = rb + rq;
  const double d2 = d.squaredNorm();
  if (d2 >= minD * minD) return false;
  const double dist = std::sqrt(d2);
  const Vec2 n = dist > 1e-9 ? Vec2(d / dist) : Vec2(1, 0);
  p = q + n * minD;
  const double vn = (v - vq).dot(n);
  if (vn < 0) v -= (1 + e) * vn * n;
  return true;
}

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace

void Sim::stepBall() {
  BallState& b = state_.ball;
  // Outside Playing the ball is a referee's business: it lies still where it was placed and
  // robots do not move it.
  if (state_.game != GameState::Playing) {
    b.velocity = {0, 0};
    return;
  }
  const Vec2 previous = b.position;
  const double speed = b.velocity.norm();
  if (speed > 0) {
    // Exact integration of constant deceleration, so the stopping distance is v^2 / (2 a)
    // independent of the step size.
    const double a = config_.ball.deceleration;
    const Vec2 dir = b.velocity / speed;
    if (speed > a * dt_) {
      b.position += dir * (speed * dt_ - 0.5 * a * dt_ * dt_);
      b.velocity = dir * (speed - a * dt_);
    } else {
      b.position += dir * (speed * speed / (2 * a));
      b.velocity = {0, 0};
    }
  }
  ballContacts();
  checkBallOut(previous);
}

void Sim::ballContacts() {
  BallState& b = state_.ball;
  const double rb = config_.ball.radius;
  const double rr = config_.robot.radius;
  for (const RobotState& r : state_.robots) {
    if (!r.active()) continue;
    bool touched;
    if (r.blockRemaining > 0) {
      // A diving goalkeeper covers a segment to its side (both sides, half each, for centre).
      const double c = std::cos(r.pose.theta), s = std::sin(r.pose.theta);
      const Vec2 side(-s, c);  // robot's left in the field frame
      const double reach = config_.robot.blockReach;
      const Vec2 from = r.pose.position() + side * (r.blockSide == 0 ? -reach / 2 : 0.0);
      const Vec2 to =
          r.pose.position() + side * (r.blockSide == 0 ? reach / 2 : r.blockSide * reach);
      const Vec2 q = closestOnSegment(from, to, b.position);
      touched =
          bounce(b.position, b.velocity, rb, q, rr, Vec2(0, 0), config_.ball.robotRestitution);
    } else {
      touched = bounce(b.position, b.velocity, rb, r.pose.position(), rr, r.fieldVelocity,
                       config_.ball.robotRestitution);
    }
    if (touched) {
      b.lastTouchTeam = r.team;
      b.lastTouchRobot = r.number;
    }
  }
  for (const Vec2& post : field_.posts()) {
    bounce(b.position, b.velocity, rb, post, config_.field.goalPostRadius, Vec2(0, 0),
           config_.ball.postRestitution);
  }
}

void Sim::checkBallOut(const Vec2& previous) {
  BallState& b = state_.ball;
  const double rb = config_.ball.radius;
  const double hx = field_.halfLength(), hy = field_.halfWidth();
  Vec2& p = b.position;
  // Interpolates where the segment previous -> p crosses coordinate `line` on axis `axis`.
  auto crossing = [&](int axis, double line) {
    const double from = previous[axis], to = p[axis];
    const double t =
        std::abs(to - from) > 1e-12 ? std::clamp((line - from) / (to - from), 0.0, 1.0) : 1.0;
    return previous + t * (p - previous);
  };
  auto placeOut = [&](const Vec2& where, int kind) {
    p = where;
    b.velocity = {0, 0};
    if (b.lastTouchTeam >= 0) ++state_.stats[b.lastTouchTeam].outOfField;
    pushEvent(EventType::OutOfField, b.lastTouchTeam, b.lastTouchRobot, kind, where);
  };

  for (const double s : {1.0, -1.0}) {
    if (s * p.x() <= hx + rb) continue;  // not entirely beyond this goal line
    const Vec2 at = crossing(0, s * (hx + rb));
    const int defending = s > 0 ? 1 : 0;  // team 1 defends the goal at +x
    if (std::abs(at.y()) <= field_.goalHalfWidth()) {
      const int scoring = 1 - defending;  // also for own goals
      ++state_.score[scoring];
      ++state_.stats[scoring].goals;
      pushEvent(EventType::Goal, scoring, b.lastTouchRobot, 0, at);
      state_.kickoffTeam = defending;  // the team that conceded kicks off
      enterState(GameState::Ready);
      return;
    }
    const double side = at.y() >= 0 ? 1.0 : -1.0;
    if (b.lastTouchTeam == defending) {
      placeOut({s * hx, side * hy}, 2);  // corner kick: at the corner
    } else {
      // Goal kick: at the goal area corner on the side where the ball went out.
      placeOut({s * (hx - config_.field.goalAreaLength), side * config_.field.goalAreaWidth / 2},
               1);
    }
    return;
  }
  if (std::abs(p.y()) > hy + rb) {
    const double side = p.y() > 0 ? 1.0 : -1.0;
    const Vec2 at = crossing(1, side * (hy + rb));
    placeOut({std::clamp(at.x(), -hx, hx), side * hy}, 0);  // kick-in at the touch line
  }
}

}  // namespace libero::sim2d
