// TeamBall and its fusion: largest cluster, e^(-alpha d) weights, smoothing.
#include <catch2/catch.hpp>

#include "rig.hpp"
#include "team_ball_fusion.hpp"

using namespace positioning_test;
using libero::positioning::TeamBallFusion;

TEST_CASE("TeamBall fusion: an outlier sighting is rejected", "[positioning][teamball]") {
  TeamBallFusion f;
  f.add(Vec2(1.0, 1.0), 1.0);
  f.add(Vec2(1.1, 0.9), 2.0);
  f.add(Vec2(0.95, 1.05), 1.5);
  f.add(Vec2(-3.0, -2.0), 0.2);  // one robot sees a false ball, close and confident
  const auto r = f.fuse(0.5, 0.5);
  CHECK(r.clusterSize == 3);
  CHECK((r.ball - Vec2(1.0, 1.0)).norm() < 0.15);
}

TEST_CASE("TeamBall fusion: the closer observer weighs more", "[positioning][teamball]") {
  TeamBallFusion f;
  f.add(Vec2(0.0, 0.0), 0.5);  // near observer
  f.add(Vec2(0.4, 0.0), 4.0);  // far observer
  const auto r = f.fuse(1.0, 1.0);
  REQUIRE(r.clusterSize == 2);
  // Weights e^-0.5 and e^-4: the mean is e^-4/(e^-0.5+e^-4) of the way to the far sighting.
  const double expected = 0.4 * std::exp(-4.0) / (std::exp(-0.5) + std::exp(-4.0));
  CHECK(r.ball.x() == Approx(expected));
  CHECK(r.ball.x() < 0.05);
}

TEST_CASE("TeamBall: no recent sighting is FAILURE", "[positioning][teamball]") {
  Rig rig("<TeamBall/>");
  rig.world.ballAge = 5.0;
  TeamBallObservation old;
  old.number = 2;
  old.ball = {1, 1};
  old.age = 3.0;
  rig.world.teamBalls = {old};
  CHECK(rig.tick() == Status::Failure);
}

TEST_CASE("TeamBall: own and teammates' sightings make the team ball; outlier ignored",
          "[positioning][teamball]") {
  Rig rig("<TeamBall/>");
  rig.setParam("teamball.smoothing", 0.0);
  rig.world.self = Pose2{0, 0, 0};
  seeBall(rig.world, Vec2(2.0, 0.0));
  auto obs = [](int n, double x, double y, double d) {
    TeamBallObservation o;
    o.number = n;
    o.ball = {x, y};
    o.distance = d;
    return o;
  };
  rig.world.teamBalls = {obs(2, 2.1, 0.1, 1.0), obs(3, -2.0, 2.0, 0.5)};
  REQUIRE(rig.tick() == Status::Success);
  const Vec2 b = rig.out<Vec2>("team_ball");
  CHECK((b - Vec2(2.05, 0.05)).norm() < 0.1);
}

TEST_CASE("TeamBall: stale teammate sightings are not used", "[positioning][teamball]") {
  Rig rig("<TeamBall/>");
  rig.setParam("teamball.smoothing", 0.0);
  seeBall(rig.world, Vec2(1.0, 0.0));
  TeamBallObservation o;
  o.number = 2;
  o.ball = {1.2, 0.0};
  o.distance = 0.1;
  o.age = 2.5;  // > teamball.max_age 2.0
  rig.world.teamBalls = {o};
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<Vec2>("team_ball").isApprox(Vec2(1.0, 0.0)));
}

TEST_CASE("TeamBall: small changes are smoothed exponentially, jumps are taken at once",
          "[positioning][teamball]") {
  Rig rig("<TeamBall/>");
  rig.setParam("teamball.smoothing", 0.5);
  seeBall(rig.world, Vec2(1.0, 0.0));
  REQUIRE(rig.tick() == Status::Success);
  seeBall(rig.world, Vec2(1.2, 0.0));
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<Vec2>("team_ball").x() == Approx(1.1));
  seeBall(rig.world, Vec2(-2.0, 1.0));  // beyond the cluster radius: a new situation
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<Vec2>("team_ball").isApprox(Vec2(-2.0, 1.0)));
}
