#pragma once
// Runs skills on sim2d without plugins: a registry with the built-in nodes and one folder's
// skills, a one-tree program from XML, and a loop sense (toWorldModel) -> tick -> act -> step
// for robot (team 0, number). Or ticks on a hand-made WorldModel (no simulator).
#include <libero/behavior.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>
#include <libero/world_keys.hpp>
#include <sim2d/adapter.hpp>
#include <sim2d/sim.hpp>

#include <functional>
#include <memory>
#include <random>
#include <string>

namespace libero::skills::test {

// A sim2d configuration for skill tests: `robots` per team, everyone else's defaults.
sim2d::SimConfig testConfig(int robotsTeam0 = 1, int robotsTeam1 = 1);

class SkillHarness {
 public:
  explicit SkillHarness(const std::function<void(Registry&)>& registerSkills,
                        sim2d::SimConfig config = testConfig(), std::uint64_t seed = 1);

  // Builds `<BehaviorTree ID="Main">body</BehaviorTree>`; false with `diag` filled on error.
  bool load(const std::string& body);
  void setParam(const std::string& name, const Value& value);  // throws if not declared

  // Puts every robot along the right touch line, the ball in a far corner, the game in Playing.
  void clearField();

  // One cycle on the simulator: sense, tick, send the command, step. Robot (0, number).
  Status step();
  // Steps until the root completes or `seconds` of sim time pass; returns the last status.
  Status runFor(double seconds);
  // One tick on the harness's own world model (`world`), no simulator.
  Status tickWorld();
  // One tick with TickContext::world == nullptr.
  Status tickWithoutWorld();

  sim2d::Sim sim;
  int number = 1;  // 1-based player number of the robot under test (team 0)
  WorldModel world;
  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
  Diagnostics diag;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> blackboard;
  Parameters values;
  MotionCommand command;
  std::mt19937_64 rng{7};
  std::vector<std::string> errors;  // reportError texts, from the trace sink

  // Largest robot-frame speeds commanded so far (Velocity commands).
  double maxCommandedSpeed = 0, maxCommandedTurn = 0;

 private:
  Status tickOnce(double time, double dt, const WorldModel* world);
  WorldSlots slots_{};
  std::unique_ptr<Behavior> root_;
  std::unique_ptr<TraceSink> trace_;
  sim2d::BallVelocityFilter ballFilter_;
  std::uint64_t cycle_ = 0;
};

}  // namespace libero::skills::test
