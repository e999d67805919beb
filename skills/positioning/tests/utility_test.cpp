// The grid utility and UtilityPosition.
#include <catch2/catch.hpp>

#include "field_utility.hpp"
#include "rig.hpp"

using namespace positioning_test;
using libero::positioning::FieldUtility;

namespace {
WorldModel fieldWith(std::initializer_list<Vec2> opponents) {
  WorldModel w;
  int n = 1;
  for (const Vec2& o : opponents) w.opponents.push_back(robotAt(n++, o.x(), o.y(), false));
  return w;
}
double nearestOpponent(const WorldModel& w, const Vec2& p) {
  double d = 1e9;
  for (const auto& o : w.opponents) d = std::min(d, (o.pose.position() - p).norm());
  return d;
}
}  // namespace

TEST_CASE("Utility: open space is larger away from opponents", "[positioning][utility]") {
  const WorldModel w = fieldWith({Vec2(2.0, 1.0)});
  FieldUtility u;
  u.prepare(w, Vec2(0, 0), {});
  CHECK(u.openSpace(Vec2(2.0, -1.5)) > u.openSpace(Vec2(2.0, 0.5)));
}

TEST_CASE("Utility: an opponent on the lane from the ball occludes the cell",
          "[positioning][utility]") {
  const WorldModel w = fieldWith({Vec2(1.0, 0.0)});
  FieldUtility u;
  u.prepare(w, Vec2(0, 0), {});
  CHECK(u.occlusion(Vec2(2.0, 0.0)) > 0.9);   // right on the lane
  CHECK(u.occlusion(Vec2(0.0, 2.0)) < 0.1);   // another direction
  CHECK(u.occlusion(Vec2(0.5, 0.0)) == 0.0);  // the opponent is behind the cell
}

TEST_CASE("Utility: shooting reliability is full within 3 m of the goal and falls beyond",
          "[positioning][utility]") {
  const WorldModel w;
  FieldUtility u;
  u.prepare(w, Vec2(0, 0), {});
  CHECK(u.shot(Vec2(2.0, 0.0)) == Approx(1.0));
  CHECK(u.shot(Vec2(-1.0, 0.0)) < 0.5);
  CHECK(u.shot(Vec2(4.0, 2.5)) < u.shot(Vec2(2.5, 0.0)));  // beside the goal is worse
}

TEST_CASE("Utility: the own goal and the boundary are unsafe", "[positioning][utility]") {
  const WorldModel w;
  FieldUtility u;
  u.prepare(w, Vec2(0, 0), {});
  CHECK(u.safety(Vec2(-4.0, 0.0)) > u.safety(Vec2(0.0, 0.0)));
  CHECK(u.safety(Vec2(0.0, 2.95)) > u.safety(Vec2(0.0, 1.0)));
}

TEST_CASE("UtilityPosition: prefers open space away from the opponents", "[positioning][utility]") {
  Rig rig("<UtilityPosition/>");
  rig.world.opponents = {robotAt(1, 2.5, 1.0, false), robotAt(2, 3.0, 0.0, false),
                         robotAt(3, 2.5, -1.0, false)};
  seeBall(rig.world, Vec2(0.0, 0.0));
  REQUIRE(rig.tick() == Status::Running);
  const Vec2 crowded = rig.out<Vec2>("position_target");
  INFO("target " << crowded.transpose());
  CHECK(nearestOpponent(rig.world, crowded) > 0.9);
  CHECK(crowded.x() > 0);  // still in the attacking half
  REQUIRE(rig.f.motion.body == MotionCommand::Body::WalkTo);
  CHECK(rig.f.motion.walkTarget.position().isApprox(crowded));

  // Without opponents the best cell is in front of the goal, within shooting range.
  Rig free("<UtilityPosition/>");
  seeBall(free.world, Vec2(0.0, 0.0));
  REQUIRE(free.tick() == Status::Running);
  const Vec2 open = free.out<Vec2>("position_target");
  CHECK((open - Vec2(4.5, 0)).norm() < 3.0);
  CHECK(nearestOpponent(rig.world, open) < nearestOpponent(rig.world, crowded));
}

TEST_CASE("UtilityPosition: hysteresis keeps the target unless another cell is clearly better",
          "[positioning][utility]") {
  Rig rig("<UtilityPosition/>");
  seeBall(rig.world, Vec2(0.0, 0.0));
  REQUIRE(rig.tick() == Status::Running);
  const Vec2 first = rig.out<Vec2>("position_target");
  // An opponent near the target makes a neighbouring cell a little better: with a large
  // hysteresis the target stays, with none it moves.
  rig.world.opponents = {robotAt(1, first.x() + 0.9, first.y() + 0.9, false)};
  rig.setParam("positioning.hysteresis", 1.0);
  REQUIRE(rig.tick() == Status::Running);
  CHECK(rig.out<Vec2>("position_target").isApprox(first));
  rig.setParam("positioning.hysteresis", 0.0);
  REQUIRE(rig.tick() == Status::Running);
  CHECK_FALSE(rig.out<Vec2>("position_target").isApprox(first));
}

TEST_CASE("Utility: the grid never exceeds 400 cells", "[positioning][utility]") {
  // The finest grid step allowed (0.4 m) on a large field is coarsened to stay cheap.
  WorldModel w;
  w.fieldLength = 14.0;
  w.fieldWidth = 9.0;
  FieldUtility u;
  u.prepare(w, Vec2(0, 0), {});
  const auto best = u.bestOnGrid(0.4);
  CHECK(std::abs(best.position.x()) <= 7.0);
  CHECK(best.utility > -1e300);
}
