// Rules: game states, goals and posts, out of field, penalties.
#include <catch2/catch.hpp>

#include "helpers.hpp"

#include <numbers>
#include <vector>

using namespace sim2d_test;

namespace {

void clearRobots(Sim& sim) {
  sim.placeRobot(0, 0, {-4.0, 2.6, 0});
  sim.placeRobot(1, 0, {4.0, 2.6, std::numbers::pi});
}

// Robots walk to their kick-off poses in Ready and stand otherwise; the state changes of every
// step are collected.
struct GameRun {
  Sim& sim;
  std::vector<GameState> changes;
  void step() {
    for (int t = 0; t < 2; ++t) {
      for (int r = 0; r < sim.teamSize(t); ++r) {
        MotionCommand c;
        if (sim.gameState() == GameState::Ready)
          c.walkTo(sim.kickoffPose(t, r, sim.state().kickoffTeam));
        sim.setCommand(t, r, c);
      }
    }
    sim.step();
    for (const Event& e : sim.state().events) {
      if (e.type == EventType::StateChange) changes.push_back(static_cast<GameState>(e.detail));
    }
  }
  // Steps until the game state differs from `from`; returns the seconds that took.
  double until(GameState from, int maxSteps = 100000) {
    int n = 0;
    while (sim.gameState() == from && n < maxSteps) step(), ++n;
    return n * sim.dt();
  }
};

}  // namespace

TEST_CASE("game states: initial, ready, set, playing, goal, second half, finished",
          "[sim2d][rules][game]") {
  SimConfig c;  // 5 v 5 starting at the touch line
  c.game.halfDuration = 5.0;
  Sim sim(c, 11);
  GameRun run{sim, {}};
  CHECK(sim.gameState() == GameState::Initial);
  CHECK(run.until(GameState::Initial) == Approx(c.game.initialDuration).margin(1e-9));
  CHECK(sim.gameState() == GameState::Ready);
  // Ready ends when all robots stand at their kick-off poses (here before the 10 s limit).
  const double ready = run.until(GameState::Ready);
  CHECK(ready < c.game.readyDuration);
  CHECK(sim.gameState() == GameState::Set);
  for (int t = 0; t < 2; ++t) {
    for (int r = 0; r < 5; ++r) {
      const Vec2 d = sim.state().robot(t, r).pose.position() - sim.kickoffPose(t, r, 0).position();
      CHECK(d.norm() <= c.game.readyTolerance);
    }
  }
  CHECK(run.until(GameState::Set) == Approx(c.game.setDuration).margin(1e-9));
  CHECK(sim.gameState() == GameState::Playing);
  CHECK(sim.state().kickoffTeam == 0);

  // A goal for team 0: back to Ready, team 1 kicks off.
  sim.placeRobot(1, 0, {4.0, 2.6, 0});  // goalkeeper out of the way
  sim.placeBall({4.0, 0.2}, {1.5, 0});
  run.until(GameState::Playing, 100);
  CHECK(sim.gameState() == GameState::Ready);
  CHECK(sim.state().score == std::array<int, 2>{1, 0});
  CHECK(sim.state().kickoffTeam == 1);
  CHECK(sim.perception(1, 2).ownKickoff);
  CHECK(sim.perception(0, 2).scoreOwn == 1);
  CHECK(sim.perception(1, 2).scoreOpponent == 1);

  run.until(GameState::Ready);
  run.until(GameState::Set);
  // The half clock ran for the time before the goal; the rest of the half follows.
  CHECK(sim.state().halfTimeLeft < c.game.halfDuration);
  run.until(GameState::Playing);
  CHECK(sim.gameState() == GameState::Initial);
  CHECK(sim.state().half == 2);
  CHECK(sim.state().kickoffTeam == 1);  // team 0 kicked off the first half
  CHECK(sim.state().halfTimeLeft == c.game.halfDuration);
  run.until(GameState::Initial);
  run.until(GameState::Ready);
  run.until(GameState::Set);
  CHECK(run.until(GameState::Playing) == Approx(c.game.halfDuration).margin(1e-9));
  CHECK(sim.gameState() == GameState::Finished);
  const std::vector<GameState> expected = {
      GameState::Ready, GameState::Set,     GameState::Playing, GameState::Ready,
      GameState::Set,   GameState::Playing, GameState::Initial, GameState::Ready,
      GameState::Set,   GameState::Playing, GameState::Finished};
  CHECK(run.changes == expected);
  // Nothing moves in Finished, even when told to walk.
  const Pose2 before = sim.state().robots[3].pose;
  MotionCommand walk;
  walk.setVelocity(0.3, 0, 0);
  sim.setCommand(0, 3, walk);
  sim.step();
  CHECK(sim.state().robots[3].pose == before);
}

TEST_CASE("the half clock runs only in Playing", "[sim2d][rules][game]") {
  SimConfig c = smallConfig();
  Sim sim(c, 1);
  for (int i = 0; i < 60; ++i) sim.step();  // Initial and Ready
  CHECK(sim.state().halfTimeLeft == c.game.halfDuration);
  sim.setGameState(GameState::Playing);
  for (int i = 0; i < 300; ++i) sim.step();
  CHECK(sim.state().halfTimeLeft == Approx(c.game.halfDuration - 10.0).margin(1e-6));
  CHECK(sim.perception(0, 0).halfTimeLeft == Approx(c.game.halfDuration - 10.0).margin(1e-6));
}

TEST_CASE("a ball rolled into a goal counts for the team attacking it", "[sim2d][rules][goal]") {
  for (const double side : {1.0, -1.0}) {
    Sim sim(smallConfig(), 2);
    sim.setGameState(GameState::Playing);
    clearRobots(sim);
    sim.placeBall({side * 3.5, -0.3}, {side * 1.5, 0.1});
    int goals = 0;
    Vec2 where;
    stepUntil(
        sim,
        [&] {
          for (const Event& e : sim.state().events) {
            if (e.type == EventType::Goal) ++goals, where = e.position;
          }
          return goals > 0;
        },
        200);
    const int scorer = side > 0 ? 0 : 1;
    CHECK(goals == 1);
    CHECK(sim.state().score[scorer] == 1);
    CHECK(sim.state().score[1 - scorer] == 0);
    CHECK(sim.state().stats[scorer].goals == 1);
    CHECK(std::abs(where.x()) == Approx(4.5 + sim.config().ball.radius));
    CHECK(sim.state().kickoffTeam == 1 - scorer);
    CHECK(sim.gameState() == GameState::Ready);
    CHECK(sim.state().ball.position == Vec2(0, 0));
  }
}

TEST_CASE("a ball on the line is not a goal; it must cross entirely", "[sim2d][rules][goal]") {
  Sim sim(smallConfig(), 2);
  sim.setGameState(GameState::Playing);
  clearRobots(sim);
  // Stops with its centre 3 cm behind the line: still touching it.
  const double d = 0.53, v = std::sqrt(2 * sim.config().ball.deceleration * d);
  sim.placeBall({4.0, 0}, {v, 0});
  for (int i = 0; i < 200; ++i) sim.step();
  CHECK(sim.state().ball.position.x() == Approx(4.53));
  CHECK(sim.state().score[0] == 0);
  CHECK(sim.gameState() == GameState::Playing);
}

TEST_CASE("the ball rebounds from a goal post", "[sim2d][rules][goal]") {
  Sim sim(smallConfig(), 2);
  sim.setGameState(GameState::Playing);
  clearRobots(sim);
  const Vec2 post = sim.field().posts()[1];  // x = +4.5, y > 0
  sim.placeBall({3.5, post.y()}, {1.5, 0});
  double minVx = 0;
  for (int i = 0; i < 300; ++i) {
    sim.step();
    minVx = std::min(minVx, sim.state().ball.velocity.x());
  }
  CHECK(minVx < -0.3);  // bounced back with about half its impact speed
  CHECK(sim.state().score[0] == 0);
  CHECK(sim.state().ball.position.x() < 4.5 - 0.1);
}

TEST_CASE("a ball out of the field is placed back", "[sim2d][rules][out]") {
  Sim sim(smallConfig(), 2);
  sim.setGameState(GameState::Playing);
  clearRobots(sim);
  auto outEvent = [&]() -> const Event* {
    for (const Event& e : sim.state().events)
      if (e.type == EventType::OutOfField) return &e;
    return nullptr;
  };
  SECTION("touch line: kick-in at the crossing point") {
    sim.placeBall({1.0, 2.5}, {0.5, 1.0});
    const Event* e = nullptr;
    stepUntil(
        sim, [&] { return (e = outEvent()) != nullptr; }, 200);
    REQUIRE(e);
    CHECK(e->detail == 0);
    CHECK(sim.state().ball.position.y() == 3.0);
    CHECK(sim.state().ball.position.x() == Approx(1.0 + 0.5 * 0.55 / 1.0).margin(0.02));
    CHECK(sim.state().ball.velocity.norm() == 0);
  }
  SECTION("goal line, last touched by the attackers: goal kick") {
    sim.placeBall({3.5, 1.5}, {1.5, 0});
    const Event* e = nullptr;
    stepUntil(
        sim, [&] { return (e = outEvent()) != nullptr; }, 200);
    REQUIRE(e);
    CHECK(e->detail == 1);
    CHECK(sim.state().ball.position == Vec2(4.5 - 0.6, 1.1));
  }
}

TEST_CASE("a penalized robot is removed and returns after the penalty time",
          "[sim2d][rules][penalty]") {
  SimConfig c = smallConfig(3);
  Sim sim(c, 3);
  sim.setGameState(GameState::Playing);
  sim.penalize(0, 2, 30.0);
  const RobotState& r = sim.state().robot(0, 2);
  CHECK(r.penalized);
  CHECK(std::abs(r.pose.y) > sim.field().halfWidth() + c.field.border);
  CHECK(sim.state().stats[0].penalties == 1);
  sim.step();
  CHECK(sim.perception(0, 2).penalized);
  CHECK(sim.perception(0, 2).penaltyRemaining == Approx(30.0 - sim.dt()));
  CHECK_FALSE(sim.perception(0, 2).ballSeen);
  // Teammates do not hear from it and opponents cannot see it.
  for (const PerceivedRobot& o : sim.perception(1, 1).robots)
    CHECK(!(o.teammate == false && o.number == 2));

  const int steps = stepUntil(
      sim, [&] { return !sim.state().robot(0, 2).penalized; }, 2000);
  CHECK((steps + 1) * sim.dt() == Approx(30.0).margin(sim.dt() + 1e-9));
  CHECK(sim.state().robot(0, 2).pose.x == Approx(-(4.5 - c.field.penaltyMarkDistance)));
  CHECK(std::abs(sim.state().robot(0, 2).pose.y) == 3.0);
  CHECK(sim.field().inside(sim.state().robot(0, 2).pose.position()));
}

TEST_CASE("leaving the field is penalized automatically", "[sim2d][rules][penalty]") {
  SimConfig c = smallConfig();
  Sim sim(c, 3);
  sim.setGameState(GameState::Playing);
  sim.placeRobot(0, 0, {-1.0, 2.8, std::numbers::pi / 2});
  MotionCommand out;
  out.setVelocity(0.3, 0, 0);
  sim.setCommand(0, 0, out);
  bool penalized = false;
  int reason = -1;
  stepUntil(
      sim,
      [&] {
        for (const Event& e : sim.state().events)
          if (e.type == EventType::Penalty) penalized = true, reason = e.detail;
        return penalized;
      },
      300);
  CHECK(penalized);
  CHECK(reason == 1);
  CHECK(sim.state().robot(0, 0).penaltyRemaining == Approx(c.game.penaltyDuration));
}
