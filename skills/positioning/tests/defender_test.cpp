// DefenderPosition: between goal and ball in the own half, on defender.line_x otherwise.
#include <catch2/catch.hpp>

#include "rig.hpp"

using namespace positioning_test;

TEST_CASE("DefenderPosition: ball in the own half: between the ball and the goal centre",
          "[positioning][defender]") {
  Rig rig("<DefenderPosition/>");
  const Vec2 goal(-4.5, 0), ball(-1.5, 2.0);
  seeBall(rig.world, ball);
  REQUIRE(rig.tick() == Status::Running);
  const Pose2 t = rig.out<Pose2>("defender_target");
  const Vec2 p = t.position();
  // On the segment ball-goal, defender.distance (1 m) from the ball.
  CHECK((p - ball).norm() == Approx(1.0));
  CHECK((p - ball).norm() + (goal - p).norm() == Approx((goal - ball).norm()));
  CHECK(std::remainder(t.theta - std::atan2(ball.y() - p.y(), ball.x() - p.x()), 2 * M_PI) ==
        Approx(0).margin(1e-9));  // faces the ball
  REQUIRE(rig.f.motion.body == MotionCommand::Body::WalkTo);
  CHECK(rig.f.motion.walkTarget == t);
}

TEST_CASE("DefenderPosition: a ball near the goal keeps the defender short of the goal",
          "[positioning][defender]") {
  Rig rig("<DefenderPosition/>");
  const Vec2 goal(-4.5, 0), ball(-3.5, 0.0);
  seeBall(rig.world, ball);
  REQUIRE(rig.tick() == Status::Running);
  // defender.max_fraction 0.6 of the 1 m to the goal.
  CHECK(rig.out<Pose2>("defender_target").x == Approx(-4.1));
}

TEST_CASE("DefenderPosition: ball in the opponent half: holds defender.line_x, tracking y",
          "[positioning][defender]") {
  Rig rig("<DefenderPosition/>");
  seeBall(rig.world, Vec2(2.0, 1.6));
  REQUIRE(rig.tick() == Status::Running);
  Pose2 t = rig.out<Pose2>("defender_target");
  CHECK(t.x == Approx(-2.0));
  CHECK(t.y == Approx(0.8));  // defender.y_scale 0.5
  // A LineDefense tuner pushes the line forward: the same skill now stands at +1.5.
  rig.setParam("defender.line_x", 1.5);
  REQUIRE(rig.tick() == Status::Running);
  t = rig.out<Pose2>("defender_target");
  CHECK(t.x == Approx(1.5));
  CHECK(rig.f.motion.walkTarget.x == Approx(1.5));
}
