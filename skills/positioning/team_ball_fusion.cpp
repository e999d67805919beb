#include "team_ball_fusion.hpp"

#include <algorithm>
#include <cmath>

namespace libero::positioning {

void TeamBallFusion::add(const Vec2& ball, double observerDistance) {
  if (count_ == kCapacity) return;
  // The weight's alpha is applied in fuse(); keep the distance in `weight` until then.
  sightings_[count_++] = {ball, std::max(0.0, observerDistance)};
}

TeamBallFusion::Result TeamBallFusion::fuse(double radius, double alpha) const {
  Result best;
  double bestWeight = -1;
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < count_; ++i) {
    std::size_t members = 0;
    double weight = 0;
    Vec2 sum{0, 0};
    for (std::size_t j = 0; j < count_; ++j) {
      if ((sightings_[j].ball - sightings_[i].ball).squaredNorm() > r2) continue;
      const double wj = std::exp(-alpha * sightings_[j].weight);
      ++members;
      weight += wj;
      sum += wj * sightings_[j].ball;
    }
    if (members > best.clusterSize || (members == best.clusterSize && weight > bestWeight)) {
      best.clusterSize = members;
      best.ball = weight > 0 ? Vec2(sum / weight) : sightings_[i].ball;
      bestWeight = weight;
    }
  }
  return best;
}

}  // namespace libero::positioning
