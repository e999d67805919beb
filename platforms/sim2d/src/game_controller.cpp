// Game controller: game states and their timing, halves, kick-off placement, penalties.
#include <sim2d/sim.hpp>

#include <cmath>
#include <numbers>

namespace libero::sim2d {

namespace {
constexpr double kEps = 1e-9;  // clocks are sums of dt; compare with a little slack
}

void Sim::stepGame() {
  const GameConfig& gc = config_.game;
  state_.stateTime += dt_;
  switch (state_.game) {
    case GameState::Initial:
      if (state_.stateTime >= gc.initialDuration - kEps) enterState(GameState::Ready);
      break;
    case GameState::Ready:
      if (state_.stateTime >= gc.readyDuration - kEps ||
          (gc.readyEndsWhenPositioned && allPositioned())) {
        enterState(GameState::Set);
      }
      break;
    case GameState::Set:
      if (state_.stateTime >= gc.setDuration - kEps) enterState(GameState::Playing);
      break;
    case GameState::Playing:
      // The half clock runs only while playing (a stopped clock; simpler than SPL's rules).
      state_.halfTimeLeft -= dt_;
      if (state_.halfTimeLeft <= kEps) {
        state_.halfTimeLeft = 0;
        if (state_.half == 1) {
          // Second half: the other team kicks off; both teams keep their directions.
          state_.half = 2;
          state_.halfTimeLeft = gc.halfDuration;
          state_.kickoffTeam = 1 - gc.firstKickoffTeam;
          enterState(GameState::Initial);
        } else {
          enterState(GameState::Finished);
        }
      }
      break;
    case GameState::Finished: break;
  }
}

void Sim::enterState(GameState s) {
  state_.game = s;
  state_.stateTime = 0;
  pushEvent(EventType::StateChange, -1, -1, static_cast<int>(s), state_.ball.position);
  switch (s) {
    case GameState::Initial:
    case GameState::Ready: placeBall({0, 0}); break;
    case GameState::Set:
      placeBall({0, 0});
      placeForSet();
      break;
    case GameState::Playing:
    case GameState::Finished: break;
  }
}

bool Sim::allPositioned() const {
  const double tol2 = config_.game.readyTolerance * config_.game.readyTolerance;
  for (const RobotState& r : state_.robots) {
    if (!r.active()) continue;
    const Pose2 k = kickoffPose(r.team, r.number, state_.kickoffTeam);
    if ((r.pose.position() - k.position()).squaredNorm() > tol2) return false;
  }
  return true;
}

void Sim::placeForSet() {
  // The referee's manual placement, simplified: a robot outside the field, in the opponent
  // half, or (for the defending team) inside the centre circle goes to its kick-off pose.
  const double circle = config_.field.centreCircleRadius;
  for (std::size_t i = 0; i < state_.robots.size(); ++i) {
    RobotState& r = state_.robots[i];
    if (!r.active()) continue;
    const Vec2 p = r.pose.position();
    const bool illegal = !field_.inside(p) || attackSign(r.team) * p.x() > 0 ||
                         (r.team != state_.kickoffTeam && p.norm() < circle);
    if (illegal) placeRobot(r.team, r.number, kickoffPose(r.team, r.number, state_.kickoffTeam));
  }
}

void Sim::penalize(int team, int robot, double seconds) {
  penalizeRobot(index(team, robot), seconds, 0);
}

void Sim::penalizeRobot(std::size_t i, double seconds, int reason) {
  RobotState& r = state_.robots[i];
  r.penaltyRemaining = seconds;
  if (r.penalized) return;  // a second penalty only resets the time
  r.penalized = true;
  r.fallen = false;
  r.getUpRemaining = r.kickRemaining = r.blockRemaining = 0;
  // Out of play: parked beyond the carpet next to the own half, clear of everything.
  const double s = attackSign(r.team);
  placeRobot(r.team, r.number,
             {-s * (0.5 + 0.4 * r.number), -s * (field_.halfWidth() + config_.field.border + 0.5),
              s * std::numbers::pi / 2});
  ++state_.stats[r.team].penalties;
  pushEvent(EventType::Penalty, r.team, r.number, reason, r.pose.position());
}

void Sim::stepPenalties() {
  if (state_.game == GameState::Finished) return;
  for (std::size_t i = 0; i < state_.robots.size(); ++i) {
    RobotState& r = state_.robots[i];
    if (!r.penalized) continue;
    r.penaltyRemaining -= dt_;
    if (r.penaltyRemaining <= kEps) returnFromPenalty(i);
  }
}

void Sim::returnFromPenalty(std::size_t i) {
  RobotState& r = state_.robots[i];
  r.penalized = false;
  r.penaltyRemaining = 0;
  // SPL style: back at the own half's penalty-mark line on the touch line away from the ball,
  // facing into the field.
  const double s = attackSign(r.team);
  const double y = state_.ball.position.y() >= 0 ? -field_.halfWidth() : field_.halfWidth();
  placeRobot(r.team, r.number,
             {-s * (field_.halfLength() - config_.field.penaltyMarkDistance), y,
              y < 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2});
  pushEvent(EventType::PenaltyEnd, r.team, r.number, 0, r.pose.position());
}

void Sim::checkLeavingField() {
  // Automatic rule: "leaving the field" in Playing, when the robot's centre is beyond a line
  // by more than the margin.
  if (!config_.game.leavingFieldPenalty || state_.game != GameState::Playing) return;
  for (std::size_t i = 0; i < state_.robots.size(); ++i) {
    const RobotState& r = state_.robots[i];
    if (r.active() && !field_.inside(r.pose.position(), config_.game.leavingFieldMargin)) {
      penalizeRobot(i, config_.game.penaltyDuration, 1);
    }
  }
}

}  // namespace libero::sim2d
