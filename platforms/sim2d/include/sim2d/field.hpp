#pragma once
// Field geometry derived from FieldConfig: the numbers the physics and rules ask for.
#include <sim2d/config.hpp>
#include <sim2d/world.hpp>

#include <array>

namespace libero::sim2d {

class FieldGeometry {
 public:
  explicit FieldGeometry(const FieldConfig& c);

  const FieldConfig& config() const { return c_; }
  double halfLength() const { return c_.length / 2; }
  double halfWidth() const { return c_.width / 2; }
  double goalHalfWidth() const { return c_.goalWidth / 2; }

  // Inside the lines (grown by margin; the lines belong to the field).
  bool inside(const Vec2& p, double margin = 0) const;
  // Inside the carpet (lines + border).
  Vec2 clampToCarpet(const Vec2& p, double radius) const;
  // The centre of the goal that `team` attacks / defends.
  Vec2 opponentGoal(int team) const { return {attackSign(team) * halfLength(), 0}; }
  Vec2 ownGoal(int team) const { return {-attackSign(team) * halfLength(), 0}; }
  bool inOwnPenaltyArea(int team, const Vec2& p) const;
  // Post centres: [0],[1] at x = +length/2 (y = -, +), [2],[3] at x = -length/2.
  const std::array<Vec2, 4>& posts() const { return posts_; }

 private:
  FieldConfig c_;
  std::array<Vec2, 4> posts_;
};

// Angle wrapped into (-pi, pi].
double wrapAngle(double a);

}  // namespace libero::sim2d
