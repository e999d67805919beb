// GoalkeeperPosition on sim2d: the keeper ends on the line ball → own goal centre.
#include <catch2/catch.hpp>

#include <sim2d/adapter.hpp>

#include "rig.hpp"

using namespace positioning_test;
namespace s2 = libero::sim2d;

namespace {

// Distance of p from the line through a and b.
double offLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  const Vec2 r = p - a;
  return std::abs(d.x() * r.y() - d.y() * r.x());
}

// Team 0's robot 1 (the simulator's own frame equals team 0's field frame) runs the skill.
struct SimKeeper {
  s2::SimConfig config() {
    s2::SimConfig c;
    c.robots = {1, 1};
    c.game.startInKickoffPositions = true;
    return c;
  }
  s2::Sim sim{config(), 7};
  Rig rig{"<GoalkeeperPosition/>"};

  SimKeeper() {
    sim.setGameState(s2::GameState::Playing);
    sim.placeRobot(0, 0, Pose2{-4.3, 0.0, 0.0});
    sim.placeRobot(1, 0, Pose2{-3.0, 2.5, 0.0});  // the opponent stands aside, out of the way
  }
  Vec2 keeper() const { return sim.state().robot(0, 0).pose.position(); }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) {
      s2::toWorldModel(sim, 0, 1, rig.world);
      rig.f.motion.clear();
      REQUIRE(rig.tick() == Status::Running);
      sim.setCommand(0, 0, rig.f.motion);
      sim.step();
    }
  }
};

}  // namespace

TEST_CASE("GoalkeeperPosition: the keeper cuts the shooting angle for every ball position",
          "[positioning][goalkeeper][sim2d]") {
  const Vec2 goal(-4.5, 0.0);
  for (const Vec2& ball : {Vec2(-2.0, 1.0), Vec2(-1.0, -1.5), Vec2(0.5, 0.4), Vec2(-3.0, -0.6)}) {
    SimKeeper k;
    k.sim.placeBall(ball);
    k.run(240);  // 8 s
    INFO("ball " << ball.transpose() << " keeper " << k.keeper().transpose());
    CHECK(offLine(k.keeper(), ball, goal) < 0.1);
    CHECK(k.keeper().x() == Approx(-4.5 + 0.3).margin(0.1));  // on its line, goalkeeper.depth
    // It faces the ball.
    const double heading = k.sim.state().robot(0, 0).pose.theta;
    const Vec2 toBall = ball - k.keeper();
    CHECK(std::abs(std::remainder(heading - std::atan2(toBall.y(), toBall.x()), 2 * M_PI)) < 0.3);
  }
}

TEST_CASE("GoalkeeperPosition: the keeper stays within goalkeeper.max_lateral",
          "[positioning][goalkeeper]") {
  Rig rig("<GoalkeeperPosition/>");
  rig.world.self = Pose2{-4.2, 0, 0};
  seeBall(rig.world, Vec2(-4.0, 2.8));  // almost on the goal line, far to the side
  REQUIRE(rig.tick() == Status::Running);
  const Pose2 t = rig.out<Pose2>("goalkeeper_target");
  CHECK(t.y == Approx(0.6));
  rig.setParam("goalkeeper.max_lateral", 0.4);
  REQUIRE(rig.tick() == Status::Running);
  CHECK(rig.out<Pose2>("goalkeeper_target").y == Approx(0.4));
  CHECK(rig.f.motion.body == MotionCommand::Body::WalkTo);
}

TEST_CASE("GoalkeeperPosition: the keeper moves to where a rolling ball will be",
          "[positioning][goalkeeper]") {
  Rig rig("<GoalkeeperPosition/>");
  rig.setParam("goalkeeper.prediction_time", 1.0);
  rig.world.self = Pose2{-4.2, 0, 0};
  // The ball rolls at 1 m/s toward +y (no friction), seen at 30 Hz.
  for (int k = 0; k <= 30; ++k) {
    rig.world.time = k / 30.0;
    seeBall(rig.world, Vec2(-2.0, -1.0 + k / 30.0));
    REQUIRE(rig.tick() == Status::Running);
  }
  // Now at (-2, 0); predicted 1 s ahead at (-2, 1): target y = 0.3 / 2.5 * 1 = 0.12, not 0.
  CHECK(rig.out<Pose2>("goalkeeper_target").y == Approx(0.12).margin(0.03));
}
