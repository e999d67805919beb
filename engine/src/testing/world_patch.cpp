#include "testing/physics_setup.hpp"

#include <cmath>

namespace libero::testing {

namespace {
std::vector<PerceivedRobot> robots(const std::vector<Pose2>& poses, bool teammate, int skipNumber) {
  std::vector<PerceivedRobot> out;
  int number = 1;
  for (const auto& p : poses) {
    if (teammate && number == skipNumber) ++number;
    PerceivedRobot r;
    r.number = number++;
    r.pose = p;
    r.teammate = teammate;
    out.push_back(r);
  }
  return out;
}
}  // namespace

void applyPatch(const WorldPatch& p, WorldModel& w) {
  if (p.self) w.self = *p.self;
  if (p.ball) {
    w.ballField = *p.ball;
    if (!p.ballSeen) w.ballSeen = true, w.ballAge = 0;
  }
  if (p.ballVelocity) w.ballVelocity = *p.ballVelocity;
  if (p.ballSeen) {
    w.ballSeen = *p.ballSeen;
    if (w.ballSeen) w.ballAge = 0;
  }
  if (p.teammates) w.teammates = robots(*p.teammates, true, w.number);
  if (p.opponents) w.opponents = robots(*p.opponents, false, 0);
  if (p.gameState) w.gameState = *p.gameState;
  if (p.scoreOwn) w.scoreOwn = *p.scoreOwn;
  if (p.scoreOpponent) w.scoreOpponent = *p.scoreOpponent;
  if (p.timeLeft) w.timeLeft = *p.timeLeft;
  if (p.penalized) w.penalized = *p.penalized;
  if (p.fallen) w.fallen = *p.fallen;
  if (p.kickoffOwn) w.kickoffOwn = *p.kickoffOwn;
  if (p.half) w.half = *p.half;
  if (p.teamBall) {
    // Reported by the first teammate (or, with none placed, the number after the own one).
    const int from = w.teammates.empty() ? w.number % 7 + 1 : w.teammates.front().number;
    w.teamBalls = {TeamBallObservation{from, *p.teamBall, 1.0, 0.0}};
  }
}

void advanceScriptedWorld(WorldModel& w, double time, double dt) {
  w.time = time;
  if (w.ballSeen)
    w.ballAge = 0;
  else
    w.ballAge += dt;
  if (w.gameState == GameState::Playing && w.timeLeft > 0)
    w.timeLeft = std::max(0.0, w.timeLeft - dt);
  if (w.penalized && w.penaltyRemaining > 0)
    w.penaltyRemaining = std::max(0.0, w.penaltyRemaining - dt);
  const double dx = w.ballField.x() - w.self.x, dy = w.ballField.y() - w.self.y;
  const double c = std::cos(w.self.theta), s = std::sin(w.self.theta);
  w.ballRelative = {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace libero::testing
