#pragma once
// sim2d: a deterministic 2D soccer simulator for Libero. Steppable tick by tick, headless,
// much faster than real time. The same configuration, seed and command sequence give the
// same run bit for bit (see docs/sim2d.md for what exactly is guaranteed).
#include <sim2d/config.hpp>
#include <sim2d/field.hpp>
#include <sim2d/perception.hpp>
#include <sim2d/team_channel.hpp>
#include <sim2d/world.hpp>

#include <libero/motion.hpp>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace libero::sim2d {

class Sim {
 public:
  // Throws std::runtime_error if the configuration is inconsistent.
  Sim(SimConfig config, std::uint64_t seed);

  const SimConfig& config() const { return config_; }
  const FieldGeometry& field() const { return field_; }
  double dt() const { return dt_; }
  int teamSize(int team) const { return state_.teamSize[static_cast<std::size_t>(team)]; }

  // The command stays in force until the next setCommand (as a walk engine keeps walking).
  void setCommand(int team, int robot, const MotionCommand& command);

  // Advances the world by dt = 1 / rate: motion, collisions, ball, rules, team messages and
  // then perception of every robot.
  void step();

  const WorldState& state() const { return state_; }
  double time() const { return state_.time; }
  GameState gameState() const { return state_.game; }

  // What (team, robot) perceived at the end of the last step (computed in step(), so reading
  // it any number of times does not change the run).
  const Perception& perception(int team, int robot) const;
  Perception perceive(int team, int robot) const { return perception(team, robot); }

  // Team messages (see TeamChannel). receive() gives what arrived during the last step.
  bool send(int team, int robot, const std::vector<std::uint8_t>& bytes);
  const std::vector<TeamMessage>& receive(int team, int robot) const;
  const TeamChannel& teamChannel() const { return channel_; }

  // Removes the robot from the field for `seconds` (it returns at its own half's touch line).
  void penalize(int team, int robot, double seconds);
  // Makes a standing robot fall (for tests and scenarios).
  void knockDown(int team, int robot);

  // Scenario hooks: they change the world between steps without consuming random numbers.
  void placeRobot(int team, int robot, const Pose2& pose);
  void placeBall(const Vec2& position, const Vec2& velocity = {0, 0});
  void setGameState(GameState state);  // jumps there (the entry actions of that state run)

  // Where (team, robot) should stand for a kick-off by kickoffTeam.
  Pose2 kickoffPose(int team, int robot, int kickoffTeam) const;

  // FNV-1a over the raw bytes of clock, game state, score, ball and all robot states.
  std::uint64_t stateHash() const;

 private:
  std::size_t index(int team, int robot) const;
  void pushEvent(EventType type, int team, int robot, int detail, const Vec2& where);
  void fall(std::size_t i, int reason);

  // robot_motion.cpp
  void stepRobots();
  void moveRobot(std::size_t i);
  Vec2 walkToVelocity(const RobotState& r, const Pose2& target, double& turnRate) const;
  void tryKick(std::size_t i);
  void collideRobots();
  // ball.cpp
  void stepBall();
  void ballContacts();
  void checkBallOut(const Vec2& previous);
  // game_controller.cpp
  void stepGame();
  void enterState(GameState s);
  void placeForSet();
  void stepPenalties();
  void checkLeavingField();
  bool allPositioned() const;
  void returnFromPenalty(std::size_t i);
  void penalizeRobot(std::size_t i, double seconds, int reason);
  // perception.cpp
  void stepPerception();
  void perceiveRobot(std::size_t i);
  bool occluded(std::size_t observer, const Vec2& from, const Vec2& to, std::size_t target) const;

  SimConfig config_;
  FieldGeometry field_;
  double dt_;
  WorldState state_;
  TeamChannel channel_;
  // One random stream per subsystem, each seeded from the master seed, so that e.g. turning
  // perception off does not change the kicks.
  std::mt19937_64 motionRng_, kickRng_, perceptionRng_;
  std::vector<Pose2> locError_;          // localisation error per robot
  std::vector<std::uint16_t> contacts_;  // bit j set: robot i touched robot j last step
  std::vector<Perception> percepts_;
  bool locInitialised_ = false;
  int kickOrder_ = 0;  // alternates which team's kicks resolve first
};

}  // namespace libero::sim2d
