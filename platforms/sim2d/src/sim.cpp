// Sim: construction, the step sequence, scenario hooks and the state hash. The subsystems
// live in robot_motion.cpp, ball.cpp, game_controller.cpp and perception.cpp.
#include <sim2d/sim.hpp>

#include "random.hpp"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

namespace libero::sim2d {

Sim::Sim(SimConfig config, std::uint64_t seed)
    : config_((validate(config), std::move(config))),
      field_(config_.field),
      dt_(1.0 / config_.rate),
      channel_(config_.teamChannel, config_.robots, detail::deriveSeed(seed, 0)),
      motionRng_(detail::deriveSeed(seed, 1)),
      kickRng_(detail::deriveSeed(seed, 2)),
      perceptionRng_(detail::deriveSeed(seed, 3)) {
  state_.teamSize = config_.robots;
  state_.kickoffTeam = config_.game.firstKickoffTeam;
  state_.halfTimeLeft = config_.game.halfDuration;
  const std::size_t n = static_cast<std::size_t>(config_.robots[0] + config_.robots[1]);
  state_.robots.resize(n);
  state_.events.reserve(64);
  locError_.assign(n, Pose2{});
  contacts_.assign(n, 0);
  percepts_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    RobotState& r = state_.robots[i];
    r.team = i < static_cast<std::size_t>(config_.robots[0]) ? 0 : 1;
    r.number = static_cast<int>(i) - (r.team == 0 ? 0 : config_.robots[0]);
    if (config_.game.startInKickoffPositions) {
      r.pose = kickoffPose(r.team, r.number, state_.kickoffTeam);
    } else {
      // Robots enter at the touch line nearest to their kick-off pose, facing into the field.
      const Pose2 k = kickoffPose(r.team, r.number, state_.kickoffTeam);
      const double side = k.y > 0 ? 1.0 : k.y < 0 ? -1.0 : -attackSign(r.team);
      r.pose = {k.x, side * field_.halfWidth(), -side * std::numbers::pi / 2};
    }
    percepts_[i].robots.reserve(n + 1);
    percepts_[i].team = r.team;
    percepts_[i].number = r.number;
  }
  stepPerception();  // a valid perception before the first step
}

std::size_t Sim::index(int team, int robot) const {
  if (team < 0 || team > 1 || robot < 0 || robot >= state_.teamSize[team]) {
    throw std::out_of_range("sim2d: no robot " + std::to_string(robot) + " in team " +
                            std::to_string(team));
  }
  return static_cast<std::size_t>(team == 0 ? robot : state_.teamSize[0] + robot);
}

void Sim::setCommand(int team, int robot, const MotionCommand& command) {
  state_.robots[index(team, robot)].command = command;
}

void Sim::step() {
  state_.events.clear();
  stepRobots();
  stepBall();
  stepPenalties();
  checkLeavingField();  // after the countdown, so a new penalty starts with its full time
  stepGame();
  state_.time += dt_;
  ++state_.step;
  channel_.deliver(state_.time);
  stepPerception();
}

const Perception& Sim::perception(int team, int robot) const {
  return percepts_[index(team, robot)];
}

bool Sim::send(int team, int robot, const std::vector<std::uint8_t>& bytes) {
  index(team, robot);  // range check
  return channel_.send(team, robot, bytes, state_.time);
}

const std::vector<TeamMessage>& Sim::receive(int team, int robot) const {
  index(team, robot);
  return channel_.inbox(team, robot);
}

void Sim::pushEvent(EventType type, int team, int robot, int detail, const Vec2& where) {
  state_.events.push_back(Event{type, team, robot, detail, state_.time, where});
}

void Sim::fall(std::size_t i, int reason) {
  RobotState& r = state_.robots[i];
  if (r.fallen || r.penalized) return;
  r.fallen = true;
  r.getUpRemaining = 0;
  r.kickRemaining = 0;
  r.velocity = {0, 0};
  r.fieldVelocity = {0, 0};
  r.turnRate = 0;
  if (reason != 2) ++state_.stats[r.team].falls;  // a block dive is deliberate
  pushEvent(EventType::Fall, r.team, r.number, reason, r.pose.position());
}

void Sim::knockDown(int team, int robot) { fall(index(team, robot), 1); }

void Sim::placeRobot(int team, int robot, const Pose2& pose) {
  RobotState& r = state_.robots[index(team, robot)];
  r.pose = {pose.x, pose.y, wrapAngle(pose.theta)};
  r.velocity = {0, 0};
  r.fieldVelocity = {0, 0};
  r.turnRate = 0;
  r.kickRemaining = 0;
  contacts_[index(team, robot)] = 0;
}

void Sim::placeBall(const Vec2& position, const Vec2& velocity) {
  state_.ball.position = position;
  state_.ball.velocity = velocity;
}

void Sim::setGameState(GameState s) { enterState(s); }

Pose2 Sim::kickoffPose(int team, int robot, int kickoffTeam) const {
  const auto& poses = config_.game.kickoffPoses;
  const int striker = std::min(1, state_.teamSize[team] - 1);
  Pose2 p = (team == kickoffTeam && robot == striker) ? config_.game.kickoffStriker
            : robot < static_cast<int>(poses.size())  ? poses[static_cast<std::size_t>(robot)]
                                                      : Pose2{-1.5, 0, 0};
  if (team == 1) p = {-p.x, -p.y, wrapAngle(p.theta + std::numbers::pi)};
  return p;
}

namespace {

struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  }
  void d(double v) { bytes(&v, sizeof v); }
  void i(std::int64_t v) { bytes(&v, sizeof v); }
  void v(const Vec2& x) { d(x.x()), d(x.y()); }
};

}  // namespace

std::uint64_t Sim::stateHash() const {
  Fnv1a f;
  f.d(state_.time);
  f.i(static_cast<std::int64_t>(state_.step));
  f.i(static_cast<int>(state_.game));
  f.d(state_.stateTime);
  f.i(state_.half);
  f.d(state_.halfTimeLeft);
  f.i(state_.kickoffTeam);
  f.i(state_.score[0]), f.i(state_.score[1]);
  f.v(state_.ball.position), f.v(state_.ball.velocity);
  f.i(state_.ball.lastTouchTeam);
  for (const RobotState& r : state_.robots) {
    f.d(r.pose.x), f.d(r.pose.y), f.d(r.pose.theta);
    f.v(r.velocity), f.d(r.turnRate), f.d(r.headYaw);
    f.i(r.fallen), f.d(r.getUpRemaining), f.d(r.kickRemaining), f.d(r.blockRemaining);
    f.i(r.penalized), f.d(r.penaltyRemaining);
  }
  return f.h;
}

}  // namespace libero::sim2d
