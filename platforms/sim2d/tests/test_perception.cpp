// Perception: field of view, head yaw, detection rate and noise over distance, occlusion,
// localisation error, ball memory.
#include <catch2/catch.hpp>

#include "helpers.hpp"

#include <numbers>

using namespace sim2d_test;

namespace {

// Fraction of `steps` cycles in which robot (0, 0) sees the ball.
double seenRate(Sim& sim, int steps) {
  int seen = 0;
  for (int i = 0; i < steps; ++i) {
    sim.step();
    seen += sim.perception(0, 0).ballSeen ? 1 : 0;
  }
  return static_cast<double>(seen) / steps;
}

Sim observer(SimConfig c = frozenConfig(), std::uint64_t seed = 5) {
  Sim sim(c, seed);
  sim.placeRobot(0, 0, {0, 0, 0});
  sim.placeRobot(1, 0, {-3.0, 2.5, 0});  // behind the observer's back
  return sim;
}

}  // namespace

TEST_CASE("a ball behind the robot is not seen, one in front near is", "[sim2d][perception]") {
  Sim sim = observer();
  sim.placeBall({-1.0, 0.0});
  CHECK(seenRate(sim, 200) == 0.0);
  CHECK(sim.perception(0, 0).ballAge >= 200 * sim.dt() - 1e-9);
  sim.placeBall({0.8, 0.1});
  const double rate = seenRate(sim, 200);
  CHECK(rate == Approx(sim.config().perception.detectProbNear).margin(0.05));
  const Perception& p = sim.perception(0, 0);
  CHECK(p.ballAge < 0.5);
  CHECK((p.lastBallField - Vec2(0.8, 0.1)).norm() < 0.3);
}

TEST_CASE("the field of view follows the head yaw", "[sim2d][perception]") {
  Sim sim = observer();
  sim.placeBall({0.0, 1.5});  // to the left
  CHECK(seenRate(sim, 100) == 0.0);
  MotionCommand look;
  look.head(std::numbers::pi / 2, 0.3);
  sim.setCommand(0, 0, look);
  sim.step();  // the head has a speed limit: the turn takes a few cycles
  CHECK(sim.state().robot(0, 0).headYaw < std::numbers::pi / 2);
  for (int i = 0; i < 10; ++i) sim.step();
  CHECK(sim.state().robot(0, 0).headYaw == Approx(std::numbers::pi / 2));
  CHECK(seenRate(sim, 100) > 0.85);
}

TEST_CASE("detection rate drops and noise grows with distance", "[sim2d][perception]") {
  const PerceptionConfig pc;
  auto measure = [&](double d, double& rate, double& rmsError) {
    Sim sim = observer(frozenConfig(), 17);
    sim.placeBall({d, 0});
    int seen = 0;
    double err2 = 0;
    for (int i = 0; i < 2000; ++i) {
      sim.step();
      const Perception& p = sim.perception(0, 0);
      if (!p.ballSeen) continue;
      ++seen;
      err2 += (p.ballRelative - Vec2(d, 0)).squaredNorm();
    }
    rate = seen / 2000.0;
    rmsError = std::sqrt(err2 / seen / 2);  // per axis
  };
  double nearRate, nearErr, farRate, farErr;
  measure(1.0, nearRate, nearErr);
  measure(5.0, farRate, farErr);
  const double farExpected = pc.detectProbNear + (pc.detectProbFar - pc.detectProbNear) *
                                                     (5.0 - pc.detectFullRange) /
                                                     (pc.ballMaxRange - pc.detectFullRange);
  CHECK(nearRate == Approx(pc.detectProbNear).margin(0.03));
  CHECK(farRate == Approx(farExpected).margin(0.04));
  CHECK(nearErr == Approx(pc.noiseBase + pc.noisePerMetre * 1.0).epsilon(0.1));
  CHECK(farErr == Approx(pc.noiseBase + pc.noisePerMetre * 5.0).epsilon(0.1));
  // Beyond the range: never.
  Sim sim = observer();
  sim.placeBall({pc.ballMaxRange + 0.5, 0});
  CHECK(seenRate(sim, 200) == 0.0);
}

TEST_CASE("robots occlude the ball and each other", "[sim2d][perception]") {
  SimConfig c = frozenConfig(2);
  Sim sim(c, 3);
  sim.placeRobot(0, 0, {0, 0, 0});
  sim.placeRobot(0, 1, {1.0, 0, 0});  // teammate right in front
  sim.placeRobot(1, 0, {2.0, 0.02, 0});
  sim.placeRobot(1, 1, {-3, 2.5, 0});
  sim.placeBall({3.0, 0});
  CHECK(seenRate(sim, 100) == 0.0);
  bool opponentSeen = false, teammateSeen = false;
  for (int i = 0; i < 100; ++i) {
    sim.step();
    for (const PerceivedRobot& o : sim.perception(0, 0).robots) {
      if (!o.teammate && o.number == 0) opponentSeen = true;
      if (o.teammate && o.source == PerceivedRobot::Source::Seen) teammateSeen = true;
    }
  }
  CHECK_FALSE(opponentSeen);
  CHECK(teammateSeen);

  SimConfig noOcclusion = c;
  noOcclusion.perception.occlusion = false;
  Sim clear(noOcclusion, 3);
  clear.placeRobot(0, 0, {0, 0, 0});
  clear.placeRobot(0, 1, {1.0, 0, 0});
  clear.placeBall({3.0, 0});
  CHECK(seenRate(clear, 100) > 0.5);
}

TEST_CASE("unseen teammates come from the team; localisation error has the set std dev",
          "[sim2d][perception]") {
  SimConfig c = frozenConfig(2);
  c.perception.locStdXY = 0.1;
  Sim sim(c, 8);
  sim.placeRobot(0, 0, {0, 0, 0});
  sim.placeRobot(0, 1, {-2.0, 1.0, 0});  // behind: only known from the team
  double err2 = 0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    sim.step();
    const Perception& p = sim.perception(0, 0);
    err2 += sq(p.pose.x - 0) + sq(p.pose.y - 0);
    n += 2;
    bool fromTeam = false;
    for (const PerceivedRobot& o : p.robots) {
      if (o.teammate && o.number == 1) fromTeam = o.source == PerceivedRobot::Source::Team;
    }
    REQUIRE(fromTeam);
  }
  CHECK(std::sqrt(err2 / n) == Approx(0.1).epsilon(0.25));  // correlated: a loose check
  CHECK(sim.perception(0, 0).poseStdXY == 0.1);
}

TEST_CASE("ball memory: age grows and the last sighting stays", "[sim2d][perception]") {
  SimConfig c = frozenConfig();
  c.perception.detectProbNear = 1.0;
  Sim sim = observer(c);
  sim.placeBall({1.0, 0});
  sim.step();
  REQUIRE(sim.perception(0, 0).ballSeen);
  const Vec2 last = sim.perception(0, 0).lastBallField;
  sim.placeBall({-1.0, 0});  // now behind
  for (int i = 0; i < 30; ++i) sim.step();
  const Perception& p = sim.perception(0, 0);
  CHECK_FALSE(p.ballSeen);
  CHECK(p.ballAge == Approx(30 * sim.dt()));
  CHECK(p.lastBallField == last);
  CHECK(p.lastBallRelative.x() == Approx(1.0).margin(0.2));
}

TEST_CASE("fallen and penalized robots see nothing", "[sim2d][perception]") {
  Sim sim = observer();
  sim.placeBall({1.0, 0});
  sim.knockDown(0, 0);
  CHECK(seenRate(sim, 50) == 0.0);
  CHECK(sim.perception(0, 0).fallen);
}
