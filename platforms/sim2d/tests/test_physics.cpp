// Physics: ball friction, kick noise, collision falls, walk limits, falling and getting up.
#include <catch2/catch.hpp>

#include "helpers.hpp"

#include <numbers>
#include <vector>

using namespace sim2d_test;

namespace {

// Moves both robots of a 1 v 1 out of the way (top corners, far from any ball path).
void clearRobots(Sim& sim) {
  sim.placeRobot(0, 0, {-4.0, 2.6, 0});
  sim.placeRobot(1, 0, {4.0, 2.6, std::numbers::pi});
}

double stddev(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += sq(x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST_CASE("ball stopping distance is v^2 / (2 decel)", "[sim2d][physics]") {
  for (const double decel : {0.4, 0.7}) {
    for (const double v : {0.5, 1.5, 2.2}) {
      SimConfig c = smallConfig();
      c.ball.deceleration = decel;
      Sim sim(c, 1);
      sim.setGameState(GameState::Playing);
      clearRobots(sim);
      sim.placeBall({-3.0, -1.0}, {v, 0});
      stepUntil(
          sim, [&] { return sim.state().ball.velocity.norm() == 0; }, 2000);
      const double travelled = sim.state().ball.position.x() + 3.0;
      INFO("decel " << decel << " v " << v);
      CHECK(travelled == Approx(v * v / (2 * decel)).margin(1e-9));
      CHECK(sim.state().ball.position.y() == Approx(-1.0).margin(1e-12));
    }
  }
}

TEST_CASE("kick direction noise grows with misalignment", "[sim2d][physics][kick]") {
  SimConfig c = smallConfig();
  Sim sim(c, 7);
  sim.setGameState(GameState::Playing);
  std::vector<double> stds;
  for (const double misalignment : {0.0, 0.6, 1.2}) {
    std::vector<double> errors;
    for (int k = 0; k < 500; ++k) {
      sim.placeRobot(1, 0, {4.0, 2.6, 0});
      sim.placeRobot(0, 0, {0, 0, 0});
      sim.placeBall({0.25, 0});
      MotionCommand cmd;
      cmd.kick(misalignment, 0.5);
      sim.setCommand(0, 0, cmd);
      sim.step();
      const Vec2 v = sim.state().ball.velocity;
      REQUIRE(v.norm() > 0);
      errors.push_back(wrapAngle(std::atan2(v.y(), v.x()) - misalignment));
    }
    const double expected = c.kick.directionNoiseBase + c.kick.directionNoisePerRad * misalignment;
    INFO("misalignment " << misalignment);
    CHECK(stddev(errors) == Approx(expected).epsilon(0.12));
    stds.push_back(stddev(errors));
  }
  CHECK(stds[0] < stds[1]);
  CHECK(stds[1] < stds[2]);
  CHECK(sim.state().stats[0].kicks == 1500);
}

TEST_CASE("kick speed follows strength; no kick out of reach", "[sim2d][physics][kick]") {
  SimConfig c = smallConfig();
  c.kick.speedNoise = 0;
  Sim sim(c, 3);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {0, 0, 0});
  sim.placeBall({0.25, 0});
  MotionCommand cmd;
  cmd.kick(0, 0.6);
  sim.setCommand(0, 0, cmd);
  sim.step();
  // One step of friction after the kick.
  CHECK(sim.state().ball.velocity.norm() ==
        Approx(0.6 * c.kick.maxSpeed - c.ball.deceleration * sim.dt()).margin(1e-9));

  // Ball behind the robot, or too far in front: nothing happens.
  for (const Vec2& ball : {Vec2(-0.25, 0), Vec2(0.6, 0), Vec2(0.25, 0.3)}) {
    sim.placeRobot(0, 0, {0, 0, 0});
    sim.placeBall(ball);
    const int kicks = sim.state().stats[0].kicks;
    sim.step();
    CHECK(sim.state().stats[0].kicks == kicks);
    CHECK(sim.state().ball.velocity.norm() == 0);
  }
}

TEST_CASE("collision fall rate grows with relative speed", "[sim2d][physics][collision]") {
  auto fallRate = [](double speed) {
    int falls = 0, contacts = 0;
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      Sim sim(smallConfig(), seed);
      sim.setGameState(GameState::Playing);
      sim.placeRobot(0, 0, {-0.6, 2.0, 0});
      sim.placeRobot(1, 0, {0.6, 2.0, std::numbers::pi});
      MotionCommand go;
      go.setVelocity(speed, 0, 0);
      sim.setCommand(0, 0, go);
      sim.setCommand(1, 0, go);
      stepUntil(
          sim, [&] { return sim.state().stats[0].collisions > 0; }, 300);
      REQUIRE(sim.state().stats[0].collisions == 1);
      ++contacts;
      falls += sim.state().stats[0].falls + sim.state().stats[1].falls;
    }
    return static_cast<double>(falls) / (2.0 * contacts);
  };
  const RobotConfig rc;
  const double slow = fallRate(0.08), fast = fallRate(0.3);
  // Closing speed is twice the walk speed; the model is linear in it above a threshold.
  CHECK(slow == Approx(rc.fallProbPerSpeed * (0.16 - rc.fallSpeedThreshold)).margin(0.05));
  CHECK(fast == Approx(rc.fallProbPerSpeed * (0.6 - rc.fallSpeedThreshold)).margin(0.07));
  CHECK(fast > slow + 0.3);
}

TEST_CASE("robots never overlap after collisions", "[sim2d][physics][collision]") {
  Sim sim(smallConfig(), 5);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {-0.5, 0.5, 0});
  sim.placeRobot(1, 0, {0.5, 0.5, std::numbers::pi});
  MotionCommand go;
  go.setVelocity(0.3, 0, 0);
  sim.setCommand(0, 0, go);
  sim.setCommand(1, 0, go);
  for (int i = 0; i < 120; ++i) {
    sim.step();
    const double d =
        (sim.state().robot(0, 0).pose.position() - sim.state().robot(1, 0).pose.position()).norm();
    REQUIRE(d >= 2 * sim.config().robot.radius - 1e-9);
  }
}

TEST_CASE("walk respects speed and acceleration limits", "[sim2d][physics][walk]") {
  SimConfig c = smallConfig();
  Sim sim(c, 2);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {0, 1.5, 0});  // 3 s per phase stays well inside the field
  const RobotConfig& rc = c.robot;
  for (const auto& [vx, vy] : {std::pair{5.0, 5.0}, std::pair{-3.0, 0.5}, std::pair{0.0, -4.0}}) {
    MotionCommand cmd;
    cmd.setVelocity(vx, vy, 10.0);
    sim.setCommand(0, 0, cmd);
    for (int i = 0; i < 90; ++i) {
      const RobotState before = sim.state().robot(0, 0);
      sim.step();
      const RobotState& r = sim.state().robot(0, 0);
      const double ax = r.velocity.x() >= 0 ? rc.maxForward : rc.maxBackward;
      REQUIRE(std::hypot(r.velocity.x() / ax, r.velocity.y() / rc.maxSide) <= 1 + 1e-9);
      REQUIRE(std::abs(r.turnRate) <= rc.maxTurn + 1e-12);
      REQUIRE((r.velocity - before.velocity).norm() <= rc.accel * sim.dt() + 1e-12);
      REQUIRE(std::abs(r.turnRate - before.turnRate) <= rc.turnAccel * sim.dt() + 1e-12);
      const double moved = (r.pose.position() - before.pose.position()).norm();
      REQUIRE(moved <= rc.maxForward * sim.dt() + 1e-9);
      if (i == 89) {
        // Saturated: on the limit ellipse after 3 s of acceleration.
        CHECK(std::hypot(r.velocity.x() / ax, r.velocity.y() / rc.maxSide) ==
              Approx(1).margin(1e-6));
      }
    }
  }
}

TEST_CASE("WalkTo reaches the target pose", "[sim2d][physics][walk]") {
  Sim sim(smallConfig(), 4);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {-2.0, -1.0, 0});
  sim.placeRobot(1, 0, {4.0, 2.6, 0});
  MotionCommand cmd;
  cmd.walkTo({1.0, 1.5, std::numbers::pi / 2});
  sim.setCommand(0, 0, cmd);
  for (int i = 0; i < 30 * 30; ++i) sim.step();
  const Pose2 p = sim.state().robot(0, 0).pose;
  CHECK(p.x == Approx(1.0).margin(0.03));
  CHECK(p.y == Approx(1.5).margin(0.03));
  CHECK(wrapAngle(p.theta - std::numbers::pi / 2) == Approx(0).margin(0.03));
}

TEST_CASE("a fallen robot cannot move until its get-up completes", "[sim2d][physics][fall]") {
  SimConfig c = smallConfig();
  Sim sim(c, 9);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {-2, 0, 0});
  sim.knockDown(0, 0);
  REQUIRE(sim.state().robot(0, 0).fallen);
  CHECK(sim.state().stats[0].falls == 1);
  MotionCommand walk;
  walk.setVelocity(0.3, 0, 0);
  sim.setCommand(0, 0, walk);
  for (int i = 0; i < 60; ++i) sim.step();
  CHECK(sim.state().robot(0, 0).pose.x == -2.0);
  CHECK(sim.state().robot(0, 0).fallen);
  CHECK(sim.perception(0, 0).fallen);

  MotionCommand getUp;
  getUp.specialMotion(SpecialMotion::GetUp);
  sim.setCommand(0, 0, getUp);
  sim.step();  // starts the get-up
  CHECK(sim.perception(0, 0).gettingUp);
  sim.setCommand(0, 0, walk);  // walking while getting up does nothing either
  const int steps = stepUntil(
      sim, [&] { return !sim.state().robot(0, 0).fallen; }, 1000);
  CHECK(steps * sim.dt() == Approx(c.robot.getUpTime).margin(sim.dt() + 1e-9));
  CHECK(sim.state().robot(0, 0).pose.x == -2.0);
  for (int i = 0; i < 30; ++i) sim.step();
  CHECK(sim.state().robot(0, 0).pose.x > -2.0 + 0.05);
}
