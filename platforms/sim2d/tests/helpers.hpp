#pragma once
// Shared helpers for the sim2d tests.
#include <sim2d/sim.hpp>

#include <cmath>

namespace sim2d_test {

using namespace libero;
using namespace libero::sim2d;

// Robots start at their kick-off poses; the game can be jumped to any state.
inline SimConfig smallConfig(int perTeam = 1) {
  SimConfig c;
  c.robots = {perTeam, perTeam};
  c.game.startInKickoffPositions = true;
  return c;
}

// A config in which the game stays in Initial (nobody walks, the ball lies still): for
// perception tests that place things by hand.
inline SimConfig frozenConfig(int perTeam = 1) {
  SimConfig c = smallConfig(perTeam);
  c.game.initialDuration = 1e9;
  return c;
}

// Runs steps until pred() holds or maxSteps passed; returns the number of steps done.
template <class Pred>
int stepUntil(Sim& sim, Pred pred, int maxSteps) {
  int n = 0;
  while (n < maxSteps && !pred()) {
    sim.step();
    ++n;
  }
  return n;
}

// A trivial field player: in Ready walk to the kick-off pose, in Playing get behind the ball
// (from what it perceives) and kick it toward the opponent goal; get up when fallen.
inline MotionCommand trivialBehaviour(const Sim& sim, int team, int robot) {
  const Perception& p = sim.perception(team, robot);
  MotionCommand c;
  if (p.fallen) {
    c.specialMotion(SpecialMotion::GetUp);
    return c;
  }
  if (p.game == GameState::Ready) {
    c.walkTo(sim.kickoffPose(team, robot, p.kickoffTeam));
    return c;
  }
  if (p.game != GameState::Playing) return c;
  if (!std::isfinite(p.ballAge) || p.ballAge > 2.0) {
    c.setVelocity(0, 0, 0.8);  // search: turn and scan
    c.head(0.8 * std::sin(p.time * 2), 0.3);
    return c;
  }
  const Vec2 ball = p.lastBallField;
  const Vec2 goal(attackSign(team) * 4.5, 0);
  const double dir = std::atan2(goal.y() - ball.y(), goal.x() - ball.x());
  const Vec2 behind = ball - 0.22 * Vec2(std::cos(dir), std::sin(dir));
  const double dist = (behind - p.pose.position()).norm();
  if (dist < 0.08 && std::abs(wrapAngle(p.pose.theta - dir)) < 0.3) {
    c.kick(dir, 1.0);
  } else {
    c.walkTo({behind.x(), behind.y(), dir});
  }
  c.head(std::atan2(p.lastBallRelative.y(), p.lastBallRelative.x()), 0.3);
  return c;
}

inline void commandAll(Sim& sim) {
  for (int t = 0; t < 2; ++t) {
    for (int r = 0; r < sim.teamSize(t); ++r) sim.setCommand(t, r, trivialBehaviour(sim, t, r));
  }
}

inline double sq(double x) { return x * x; }

}  // namespace sim2d_test
