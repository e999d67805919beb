// Robot motion: commands to walk velocities (with speed and acceleration limits), the WalkTo
// controller, kicks, goalkeeper blocks, falls and get-up, robot-robot collisions.
#include <sim2d/sim.hpp>

#include "random.hpp"

#include <algorithm>
#include <cmath>

namespace libero::sim2d {

namespace {

// A walk engine accepts an elliptic set of translations: full speed forward or sideways,
// less when combining them. Scaling keeps the commanded direction.
void limitVelocity(Vec2& v, double& turn, const RobotConfig& rc) {
  const double ax = v.x() >= 0 ? rc.maxForward : rc.maxBackward;
  const double s = std::hypot(v.x() / ax, v.y() / rc.maxSide);
  if (s > 1) v /= s;
  turn = std::clamp(turn, -rc.maxTurn, rc.maxTurn);
}

Vec2 toRobotFrame(const Pose2& p, const Vec2& field) {
  const Vec2 d = field - p.position();
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// Pushes a disc at p (radius r) out of a static disc at q (radius rq).
void pushOut(Vec2& p, double r, const Vec2& q, double rq) {
  const Vec2 d = p - q;
  const double minD = r + rq;
  const double d2 = d.squaredNorm();
  if (d2 >= minD * minD) return;
  const double dist = std::sqrt(d2);
  p = dist > 1e-9 ? Vec2(q + d * (minD / dist)) : Vec2(q + Vec2(minD, 0));
}

}  // namespace

void Sim::stepRobots() {
  // Kicks resolve in robot order; alternating which team goes first keeps simultaneous kicks
  // of two robots at one ball from always favouring team 0.
  const std::size_t n = state_.robots.size();
  const std::size_t first = kickOrder_ == 0 ? 0 : static_cast<std::size_t>(state_.teamSize[0]);
  kickOrder_ ^= 1;
  for (std::size_t k = 0; k < n; ++k) moveRobot((first + k) % n);
  collideRobots();
}

void Sim::moveRobot(std::size_t i) {
  RobotState& r = state_.robots[i];
  const MotionCommand& c = r.command;
  const RobotConfig& rc = config_.robot;
  if (r.penalized) return;

  // The head moves in every state (as in SPL Set) and also while fallen; it has a speed limit.
  if (c.headSet) {
    const double target = std::clamp(c.headYaw, -rc.headMaxYaw, rc.headMaxYaw);
    const double maxStep = rc.headSpeed * dt_;
    r.headYaw += std::clamp(target - r.headYaw, -maxStep, maxStep);
    r.headPitch = c.headPitch;
  }

  if (r.blockRemaining > 0) r.blockRemaining = std::max(0.0, r.blockRemaining - dt_);
  if (r.fallen) {
    // Down until GetUp is commanded; getting up takes getUpTime without moving.
    if (r.getUpRemaining > 0) {
      r.getUpRemaining -= dt_;
      if (r.getUpRemaining <= 1e-9) {
        r.fallen = false;
        r.getUpRemaining = 0;
        r.blockRemaining = 0;
        pushEvent(EventType::GetUp, r.team, r.number, 0, r.pose.position());
      }
    } else if (c.body == MotionCommand::Body::Special && c.special == SpecialMotion::GetUp &&
               r.blockRemaining <= 0) {
      r.getUpRemaining = rc.getUpTime;
    }
    return;
  }
  if (r.kickRemaining > 0) {
    r.kickRemaining -= dt_;
    if (r.kickRemaining < 1e-9) r.kickRemaining = 0;
    return;
  }

  const GameState g = state_.game;
  const bool walkAllowed = g == GameState::Ready || g == GameState::Playing;
  if (!walkAllowed) {  // Initial, Set, Finished: the robot stands (no gliding to a stop)
    r.velocity = {0, 0};
    r.fieldVelocity = {0, 0};
    r.turnRate = 0;
    return;
  }
  Vec2 want{0, 0};
  double wantTurn = 0;
  {
    switch (c.body) {
      case MotionCommand::Body::Velocity:
        want = c.velocity;
        wantTurn = c.turnRate;
        break;
      case MotionCommand::Body::WalkTo: want = walkToVelocity(r, c.walkTarget, wantTurn); break;
      case MotionCommand::Body::Kick:
        // Out of reach the robot stands; a behaviour must approach the ball itself.
        if (g == GameState::Playing) tryKick(i);
        if (r.kickRemaining > 0) return;
        break;
      case MotionCommand::Body::Special:
        if (g == GameState::Playing && (c.special == SpecialMotion::GoalkeeperBlockLeft ||
                                        c.special == SpecialMotion::GoalkeeperBlockRight ||
                                        c.special == SpecialMotion::GoalkeeperBlockCentre)) {
          fall(i, 2);
          r.blockRemaining = rc.blockDuration;
          r.blockSide = c.special == SpecialMotion::GoalkeeperBlockLeft    ? 1
                        : c.special == SpecialMotion::GoalkeeperBlockRight ? -1
                                                                           : 0;
          return;
        }
        break;
      case MotionCommand::Body::None: break;
    }
  }
  limitVelocity(want, wantTurn, rc);

  // Acceleration limit on the robot-frame velocity vector and on the turn rate.
  Vec2 dv = want - r.velocity;
  const double maxDv = rc.accel * dt_;
  const double dvNorm = dv.norm();
  if (dvNorm > maxDv) dv *= maxDv / dvNorm;
  r.velocity += dv;
  r.turnRate += std::clamp(wantTurn - r.turnRate, -rc.turnAccel * dt_, rc.turnAccel * dt_);

  // Integrate with the heading at mid-step: a turning walk moves along an arc.
  const double mid = r.pose.theta + r.turnRate * dt_ / 2;
  const double cm = std::cos(mid), sm = std::sin(mid);
  r.fieldVelocity = {cm * r.velocity.x() - sm * r.velocity.y(),
                     sm * r.velocity.x() + cm * r.velocity.y()};
  r.pose.x += r.fieldVelocity.x() * dt_;
  r.pose.y += r.fieldVelocity.y() * dt_;
  r.pose.theta = wrapAngle(r.pose.theta + r.turnRate * dt_);
}

Vec2 Sim::walkToVelocity(const RobotState& r, const Pose2& target, double& turn) const {
  const RobotConfig& rc = config_.robot;
  const Vec2 rel = toRobotFrame(r.pose, target.position());
  const double dist = rel.norm();
  const double headingErr = wrapAngle(target.theta - r.pose.theta);
  if (dist < 0.01 && std::abs(headingErr) < 0.02) {  // arrived: stand still, no dithering
    turn = 0;
    return {0, 0};
  }
  // Far away: turn toward the target and walk mostly forward (fast, as real walks are);
  // near: walk omnidirectionally while turning to the target heading. Blend in between.
  const double bearing = std::atan2(rel.y(), rel.x());
  const double w = std::clamp((dist - rc.walkOmniDistance) / rc.walkOmniDistance, 0.0, 1.0);
  turn = rc.walkTurnGain * (w * bearing + (1 - w) * headingErr);
  const double facing = std::max(0.0, std::cos(bearing));
  return rel * (rc.walkSpeedGain * (w * facing + (1 - w)));
}

void Sim::tryKick(std::size_t i) {
  RobotState& r = state_.robots[i];
  const MotionCommand& c = r.command;
  const KickConfig& kc = config_.kick;
  const Vec2 rel = toRobotFrame(r.pose, state_.ball.position);
  if (rel.x() <= 0 || rel.x() > kc.reach || std::abs(rel.y()) > kc.halfWidth) return;
  // A chosen foot needs the ball on its side (a little tolerance across the middle).
  if (c.kickFoot == Foot::Left && rel.y() < -0.03) return;
  if (c.kickFoot == Foot::Right && rel.y() > 0.03) return;

  const double misalignment = std::abs(wrapAngle(c.kickDirection - r.pose.theta));
  const double sigma = kc.directionNoiseBase + kc.directionNoisePerRad * misalignment;
  const auto [nDir, nSpeed] = detail::normal2(kickRng_);
  const double dir = c.kickDirection + sigma * nDir;
  const double speed = std::clamp(c.kickStrength, 0.0, 1.0) * kc.maxSpeed *
                       std::max(0.0, 1 + kc.speedNoise * nSpeed);
  state_.ball.velocity = {speed * std::cos(dir), speed * std::sin(dir)};
  state_.ball.lastTouchTeam = r.team;
  state_.ball.lastTouchRobot = r.number;
  ++state_.stats[r.team].kicks;
  pushEvent(EventType::Kick, r.team, r.number, 0, state_.ball.position);
  r.kickRemaining = kc.duration;
  r.velocity = {0, 0};
  r.fieldVelocity = {0, 0};
  r.turnRate = 0;
}

void Sim::collideRobots() {
  const RobotConfig& rc = config_.robot;
  const std::size_t n = state_.robots.size();
  const double minD = 2 * rc.radius;
  std::array<std::uint16_t, 2 * kMaxRobotsPerTeam> now{};
  for (std::size_t i = 0; i < n; ++i) {
    RobotState& a = state_.robots[i];
    if (!a.active()) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      RobotState& b = state_.robots[j];
      if (!b.active()) continue;
      const Vec2 d = b.pose.position() - a.pose.position();
      const double d2 = d.squaredNorm();
      if (d2 >= minD * minD) continue;
      const double dist = std::sqrt(d2);
      const Vec2 normal = dist > 1e-9 ? Vec2(d / dist) : Vec2(1, 0);
      const Vec2 half = normal * ((minD - dist) / 2);  // each robot gives way by half
      a.pose.x -= half.x(), a.pose.y -= half.y();
      b.pose.x += half.x(), b.pose.y += half.y();
      now[i] |= static_cast<std::uint16_t>(1u << j);
      if (contacts_[i] & (1u << j)) continue;  // falls are rolled once per contact
      const double relSpeed = (a.fieldVelocity - b.fieldVelocity).norm();
      ++state_.stats[a.team].collisions;
      if (b.team != a.team) ++state_.stats[b.team].collisions;
      pushEvent(EventType::Collision, a.team, a.number, b.team * 16 + b.number, a.pose.position());
      const double p =
          std::clamp(rc.fallProbPerSpeed * (relSpeed - rc.fallSpeedThreshold), 0.0, rc.fallProbMax);
      if (p <= 0) continue;
      const bool fallA = detail::chance(motionRng_, p);
      const bool fallB = detail::chance(motionRng_, p);
      if (fallA) fall(i, 0);
      if (fallB) fall(j, 0);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    contacts_[i] = now[i];
    RobotState& r = state_.robots[i];
    if (!r.active()) continue;
    // Goal posts are static obstacles; the carpet ends at the border.
    Vec2 p = r.pose.position();
    for (const Vec2& post : field_.posts())
      pushOut(p, rc.radius, post, config_.field.goalPostRadius);
    p = field_.clampToCarpet(p, rc.radius);
    r.pose.x = p.x(), r.pose.y = p.y();
  }
}

}  // namespace libero::sim2d
