// Perception: what each robot believes after a step. A camera cone that follows the head,
// detection probability and noise that worsen with distance, occlusion by robots, and a
// correlated localisation error that every field-frame estimate inherits.
#include <sim2d/sim.hpp>

#include "random.hpp"

#include <cmath>
#include <limits>

namespace libero::sim2d {

namespace {

double detectProbability(const PerceptionConfig& pc, double d, double maxRange) {
  if (d > maxRange) return 0;
  if (d <= pc.detectFullRange) return pc.detectProbNear;
  const double f = (d - pc.detectFullRange) / (maxRange - pc.detectFullRange);
  return pc.detectProbNear + (pc.detectProbFar - pc.detectProbNear) * f;
}

// Robot-frame vector of field point q seen from pose p (c, s: cos and sin of p.theta).
Vec2 toFrame(const Pose2& p, double c, double s, const Vec2& q) {
  const double dx = q.x() - p.x, dy = q.y() - p.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

Vec2 fromFrame(const Pose2& p, double c, double s, const Vec2& rel) {
  return {p.x + c * rel.x() - s * rel.y(), p.y + s * rel.x() + c * rel.y()};
}

}  // namespace

void Sim::stepPerception() {
  const PerceptionConfig& pc = config_.perception;
  const std::size_t n = state_.robots.size();
  // Localisation error: first-order Gauss-Markov, e' = a e + sqrt(1 - a^2) sigma w, which keeps
  // the std dev at sigma while making the error drift slowly like a real filter's. The first
  // draw comes from the stationary distribution.
  const double a = locInitialised_ ? std::exp(-dt_ / pc.locCorrelationTime) : 0.0;
  const double b = std::sqrt(1 - a * a);
  locInitialised_ = true;
  for (std::size_t i = 0; i < n; ++i) {
    Pose2& e = locError_[i];
    if (pc.enabled) {
      const auto [nx, ny] = detail::normal2(perceptionRng_);
      const double nt = detail::normal(perceptionRng_);
      e.x = a * e.x + b * pc.locStdXY * nx;
      e.y = a * e.y + b * pc.locStdXY * ny;
      e.theta = a * e.theta + b * pc.locStdTheta * nt;
    }
    const Pose2& t = state_.robots[i].pose;
    percepts_[i].pose = {t.x + e.x, t.y + e.y, wrapAngle(t.theta + e.theta)};
  }
  for (std::size_t i = 0; i < n; ++i) perceiveRobot(i);
}

bool Sim::occluded(std::size_t observer, const Vec2& from, const Vec2& to,
                   std::size_t target) const {
  const Vec2 ab = to - from;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0) return false;
  const double r2 = config_.robot.radius * config_.robot.radius;
  for (std::size_t k = 0; k < state_.robots.size(); ++k) {
    if (k == observer || k == target || !state_.robots[k].active()) continue;
    const Vec2 q = state_.robots[k].pose.position();
    const double t = (q - from).dot(ab) / len2;
    if (t <= 0 || t >= 1) continue;  // not between the observer and the object
    if ((from + t * ab - q).squaredNorm() < r2) return true;
  }
  return false;
}

void Sim::perceiveRobot(std::size_t i) {
  const PerceptionConfig& pc = config_.perception;
  const RobotState& r = state_.robots[i];
  Perception& p = percepts_[i];
  const int opp = 1 - r.team;

  p.poseStdXY = pc.enabled ? pc.locStdXY : 0;
  p.poseStdTheta = pc.enabled ? pc.locStdTheta : 0;
  p.fallen = r.fallen;
  p.gettingUp = r.getUpRemaining > 0;
  p.penalized = r.penalized;
  p.penaltyRemaining = r.penaltyRemaining;
  p.headYaw = r.headYaw;
  p.game = state_.game;
  p.kickoffTeam = state_.kickoffTeam;
  p.ownKickoff = state_.kickoffTeam == r.team;
  p.scoreOwn = state_.score[r.team];
  p.scoreOpponent = state_.score[opp];
  p.half = state_.half;
  p.halfTimeLeft = state_.halfTimeLeft;
  p.time = state_.time;
  p.robots.clear();
  p.ballSeen = false;

  // Believed pose: every estimate in the field frame goes through it.
  const Pose2& bp = p.pose;
  const double bc = std::cos(bp.theta), bs = std::sin(bp.theta);
  const Pose2& tp = r.pose;
  const double tc = std::cos(tp.theta), ts = std::sin(tp.theta);
  const Vec2 pos = tp.position();
  // Penalized robots are off the field; fallen ones look at the carpet.
  const bool canSee = pc.enabled && r.active() && !r.fallen;

  auto visible = [&](const Vec2& rel, double d, double maxRange, const Vec2& where,
                     std::size_t target) {
    if (d > maxRange) return false;
    // The camera cone is centred on the head yaw.
    const double bearing = wrapAngle(std::atan2(rel.y(), rel.x()) - r.headYaw);
    if (std::abs(bearing) > pc.fovHalfAngle) return false;
    if (pc.occlusion && occluded(i, pos, where, target)) return false;
    return detail::chance(perceptionRng_, detectProbability(pc, d, maxRange));
  };
  auto measure = [&](const Vec2& rel, double d) {
    const auto [n1, n2] = detail::normal2(perceptionRng_);
    const double sigma = pc.noiseBase + pc.noisePerMetre * d;
    return Vec2(rel.x() + sigma * n1, rel.y() + sigma * n2);
  };

  if (canSee) {
    const Vec2 ball = state_.ball.position;
    const Vec2 rel = toFrame(tp, tc, ts, ball);
    const double d = rel.norm();
    if (visible(rel, d, pc.ballMaxRange, ball, std::numeric_limits<std::size_t>::max())) {
      p.ballSeen = true;
      p.ballRelative = measure(rel, d);
      p.ballField = fromFrame(bp, bc, bs, p.ballRelative);
      p.ballAge = 0;
      p.lastBallField = p.ballField;
    }
  }
  if (!p.ballSeen) p.ballAge += dt_;  // stays infinite before the first sighting
  if (std::isfinite(p.ballAge)) p.lastBallRelative = toFrame(bp, bc, bs, p.lastBallField);

  for (std::size_t j = 0; j < state_.robots.size(); ++j) {
    const RobotState& o = state_.robots[j];
    if (j == i || !o.active()) continue;
    PerceivedRobot seen;
    seen.teammate = o.team == r.team;
    seen.number = o.number;
    seen.fallen = o.fallen;
    bool have = false;
    if (canSee) {
      const Vec2 rel = toFrame(tp, tc, ts, o.pose.position());
      const double d = rel.norm();
      if (visible(rel, d, pc.robotMaxRange, o.pose.position(), j)) {
        seen.source = PerceivedRobot::Source::Seen;
        seen.relative = measure(rel, d);
        const Vec2 f = fromFrame(bp, bc, bs, seen.relative);
        const double heading = o.pose.theta + pc.robotHeadingNoise * detail::normal(perceptionRng_);
        seen.pose = {f.x(), f.y(), wrapAngle(heading + (bp.theta - tp.theta))};
        have = true;
      }
    }
    if (!have && seen.teammate && pc.teammatesFromTeam) {
      // Stands in for team messages: the teammate's own belief about its pose.
      seen.source = PerceivedRobot::Source::Team;
      seen.pose = percepts_[j].pose;
      seen.relative = toFrame(bp, bc, bs, seen.pose.position());
      have = true;
    }
    if (have) p.robots.push_back(seen);
  }
}

}  // namespace libero::sim2d
