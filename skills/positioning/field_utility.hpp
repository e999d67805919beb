#pragma once
// The grid-based utility of a field position (Inha-United's positioning, docs/positioning.md):
//   U(P) = w_pos·Shot(P) + w_def·OpenSpace(P) − w_occ·Σ_o Occlusion_o(P) − w_safety·Safety(P)
// Every term is a cheap rational kernel of squared distances (no exp, no allocation), so a
// ~400-cell grid is scored in a few microseconds. Shared by UtilityPosition and SelectPassTarget.
#include <libero/world.hpp>

#include <array>
#include <cstddef>

namespace libero::positioning {

struct UtilityWeights {
  double pos = 1.0, def = 1.0, occ = 1.0, safety = 1.0;
};

// Fixed shape constants of the terms (documented in docs/positioning.md).
struct UtilityShape {
  double shotRange = 3.0;         // m: full shooting reliability within this distance of the goal
  double shotFalloff = 2.0;       // m: reliability halves this far beyond shotRange
  double openSpaceSigma = 1.0;    // m: clearance to the nearest opponent reaches 1/2 here
  double mirrorSigma = 1.0;       // m: how tightly "opposite the defenders" is meant in y
  double occlusionRadius = 0.35;  // m: an opponent this close to the lane ball→P half-blocks it
  double ownGoalFalloff = 1.5;    // m: own-goal danger halves this far from the own goal
  double edgeFalloff = 0.3;       // m: boundary danger halves this far inside the field
};

// One tick's view of the world, prepared once and then asked for any number of cells.
class FieldUtility {
 public:
  static constexpr std::size_t kMaxOpponents = 16;  // more are ignored (a team has at most 7)

  void prepare(const WorldModel& world, const Vec2& ball, const UtilityWeights& weights,
               const UtilityShape& shape = {});
  double value(const Vec2& p) const;

  // The four terms, unweighted (for tests and docs).
  double shot(const Vec2& p) const;
  double openSpace(const Vec2& p) const;
  double occlusion(const Vec2& p) const;
  double safety(const Vec2& p) const;

  // The grid over the whole field: cells of `step` metres, centred in the field. `cols`/`rows`
  // are capped so that no grid exceeds kMaxCells.
  static constexpr int kMaxCells = 400;
  struct Best {
    Vec2 position{0, 0};
    double utility = -1e300;
  };
  Best bestOnGrid(double step) const;
  // The best cell of a square neighbourhood of `centre` (radius in metres, same step).
  Best bestNear(const Vec2& centre, double radius, double step) const;

  double halfLength() const { return halfLength_; }
  double halfWidth() const { return halfWidth_; }

 private:
  UtilityWeights w_;
  UtilityShape shape_;
  double halfLength_ = 4.5, halfWidth_ = 3.0;
  Vec2 ball_{0, 0}, opponentGoal_{4.5, 0}, ownGoal_{-4.5, 0};
  std::array<Vec2, kMaxOpponents> opponents_{};
  std::size_t opponentCount_ = 0;
  bool haveDefenders_ = false;
  double mirrorY_ = 0;  // −(mean y of the opponents in their own half)
};

}  // namespace libero::positioning
