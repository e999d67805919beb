#include "field_utility.hpp"

#include <algorithm>
#include <cmath>

namespace libero::positioning {

namespace {
// s² / (s² + d²): 1 at d = 0, 1/2 at d = s, falls off like 1/d². Cheaper than a Gaussian.
inline double kernel(double d2, double s2) { return s2 / (s2 + d2); }
inline double sq(double v) { return v * v; }
}  // namespace

void FieldUtility::prepare(const WorldModel& world, const Vec2& ball, const UtilityWeights& weights,
                           const UtilityShape& shape) {
  w_ = weights;
  shape_ = shape;
  halfLength_ = world.fieldLength / 2;
  halfWidth_ = world.fieldWidth / 2;
  ball_ = ball;
  opponentGoal_ = world.opponentGoal();
  ownGoal_ = world.ownGoal();
  opponentCount_ = 0;
  double sumY = 0;
  int defenders = 0;
  for (const auto& o : world.opponents) {
    if (opponentCount_ == kMaxOpponents) break;
    opponents_[opponentCount_++] = o.pose.position();
    if (o.pose.x > 0) {  // in their own half: a defender
      sumY += o.pose.y;
      ++defenders;
    }
  }
  haveDefenders_ = defenders > 0;
  mirrorY_ = haveDefenders_ ? -sumY / defenders : 0;
}

double FieldUtility::shot(const Vec2& p) const {
  const Vec2 d = opponentGoal_ - p;
  const double dist = d.norm();
  const double beyond = std::max(0.0, dist - shape_.shotRange);
  const double reliability = kernel(beyond * beyond, sq(shape_.shotFalloff));
  // In front of the goal is better than beside it: cos of the angle off the goal's axis.
  const double frontal = dist < 1e-9 ? 1.0 : std::max(0.0, d.x() / dist);
  return reliability * (0.5 + 0.5 * frontal);
}

double FieldUtility::openSpace(const Vec2& p) const {
  double nearest2 = 1e18;
  for (std::size_t i = 0; i < opponentCount_; ++i)
    nearest2 = std::min(nearest2, (opponents_[i] - p).squaredNorm());
  const double clearance = 1.0 - kernel(nearest2, sq(shape_.openSpaceSigma));
  if (!haveDefenders_) return clearance;
  const double mirror = kernel(sq(p.y() - mirrorY_), sq(shape_.mirrorSigma));
  return clearance * (0.5 + 0.5 * mirror);
}

double FieldUtility::occlusion(const Vec2& p) const {
  const Vec2 lane = p - ball_;
  const double len2 = lane.squaredNorm();
  const double r2 = sq(shape_.occlusionRadius);
  double sum = 0;
  for (std::size_t i = 0; i < opponentCount_; ++i) {
    const Vec2 rel = opponents_[i] - ball_;
    // Only opponents beside the lane, between the ball and P, block it.
    const double t = len2 < 1e-12 ? 0.0 : rel.dot(lane) / len2;
    if (t <= 0 || t >= 1) continue;
    const double off2 = (rel - t * lane).squaredNorm();
    if (off2 > 16 * r2) continue;  // far from the lane: negligible, skip the division
    sum += kernel(off2, r2);
  }
  return sum;
}

double FieldUtility::safety(const Vec2& p) const {
  const double goal2 = (p - ownGoal_).squaredNorm();
  const double edge = std::min(halfLength_ - std::abs(p.x()), halfWidth_ - std::abs(p.y()));
  const double e = std::max(0.0, edge);
  return kernel(goal2, sq(shape_.ownGoalFalloff)) + kernel(e * e, sq(shape_.edgeFalloff));
}

double FieldUtility::value(const Vec2& p) const {
  return w_.pos * shot(p) + w_.def * openSpace(p) - w_.occ * occlusion(p) - w_.safety * safety(p);
}

FieldUtility::Best FieldUtility::bestOnGrid(double step) const {
  int cols = std::max(1, static_cast<int>(std::floor(2 * halfLength_ / step)));
  int rows = std::max(1, static_cast<int>(std::floor(2 * halfWidth_ / step)));
  while (cols * rows > kMaxCells) {  // a too fine step is coarsened, not slowed down
    cols = std::max(1, cols * 9 / 10);
    rows = std::max(1, rows * 9 / 10);
  }
  const double dx = 2 * halfLength_ / cols, dy = 2 * halfWidth_ / rows;
  Best best;
  for (int i = 0; i < cols; ++i) {
    for (int j = 0; j < rows; ++j) {
      const Vec2 p(-halfLength_ + (i + 0.5) * dx, -halfWidth_ + (j + 0.5) * dy);
      const double u = value(p);
      if (u > best.utility) best = {p, u};
    }
  }
  return best;
}

FieldUtility::Best FieldUtility::bestNear(const Vec2& centre, double radius, double step) const {
  const int n = std::clamp(static_cast<int>(std::floor(radius / step)), 0, 5);
  Best best;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      Vec2 p = centre + Vec2(i * step, j * step);
      p.x() = std::clamp(p.x(), -halfLength_, halfLength_);
      p.y() = std::clamp(p.y(), -halfWidth_, halfWidth_);
      const double u = value(p);
      if (u > best.utility) best = {p, u};
    }
  }
  return best;
}

}  // namespace libero::positioning
