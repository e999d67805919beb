#pragma once
// Bembelbots' team ball: cluster the ball sightings of all robots, keep the largest cluster and
// take its weighted mean, each sighting weighing e^(−alpha·d) with d the observer's distance to
// the ball (a near observer sees it better). Fixed capacity: no allocation.
#include <libero/types.hpp>

#include <array>
#include <cstddef>

namespace libero::positioning {

class TeamBallFusion {
 public:
  static constexpr std::size_t kCapacity = 16;  // sightings beyond this are ignored

  void clear() { count_ = 0; }
  void add(const Vec2& ball, double observerDistance);
  std::size_t size() const { return count_; }

  struct Result {
    Vec2 ball{0, 0};
    std::size_t clusterSize = 0;  // 0: no sighting at all
  };
  // The cluster of a sighting is every sighting within `radius` of it; the largest one wins
  // (ties: the larger total weight, then the earlier sighting).
  Result fuse(double radius, double alpha) const;

 private:
  struct Sighting {
    Vec2 ball{0, 0};
    double weight = 0;
  };
  std::array<Sighting, kCapacity> sightings_{};
  std::size_t count_ = 0;
};

}  // namespace libero::positioning
