#include "skill_harness.hpp"

#include <libero/loader.hpp>
#include <libero/trace.hpp>

#include <cmath>
#include <stdexcept>

namespace libero::skills::test {

namespace {
class ErrorCollector final : public TraceSink {
 public:
  explicit ErrorCollector(std::vector<std::string>& out) : out_(out) {}
  void error(const NodeInfo*, std::string_view message) override { out_.emplace_back(message); }

 private:
  std::vector<std::string>& out_;
};
}  // namespace

sim2d::SimConfig testConfig(int robotsTeam0, int robotsTeam1) {
  sim2d::SimConfig c;
  c.robots = {robotsTeam0, robotsTeam1};
  c.game.halfDuration = 1e6;  // no half time inside a test
  return c;
}

SkillHarness::SkillHarness(const std::function<void(Registry&)>& registerSkills,
                           sim2d::SimConfig config, std::uint64_t seed)
    : sim(std::move(config), seed) {
  registerBuiltinNodes(registry);
  registerSkills(registry);
  slots_ = declareWorldKeys(schema);
  trace_ = std::make_unique<ErrorCollector>(errors);
}

bool SkillHarness::load(const std::string& body) {
  diag = {};
  const std::string xml =
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
  Document doc = readXml(xml, "test.xml", diag);
  if (!diag.empty()) return false;
  program = buildProgram(registry, schema, params, {doc}, "Main", diag);
  if (!program) return false;
  blackboard = std::make_unique<Blackboard>(schema);
  values = Parameters(params);
  root_ = program->instantiate();
  return true;
}

void SkillHarness::setParam(const std::string& name, const Value& value) {
  const ParamId id = params.find(name);
  if (id == kNoParam) throw std::logic_error("parameter '" + name + "' is not used by the program");
  values.set(id, value);
}

void SkillHarness::clearField() {
  for (int t = 0; t < 2; ++t)
    for (int r = 0; r < sim.teamSize(t); ++r)
      sim.placeRobot(t, r, Pose2{-4.0 + 0.5 * (t * 7 + r), -2.9, 0});
  sim.placeBall(Vec2(4.0, 2.8));
  sim.setGameState(sim2d::GameState::Playing);
}

Status SkillHarness::tickOnce(double time, double dt, const WorldModel* w) {
  writeWorld(*blackboard, slots_, world);
  TickContext ctx;
  ctx.time = time;
  ctx.dt = dt;
  ctx.cycle = cycle_++;
  ctx.rng = &rng;
  ctx.blackboard = blackboard.get();
  ctx.params = &values;
  ctx.motion = &command;
  ctx.trace = trace_.get();
  ctx.world = w;
  command.clear();
  Status s = root_->tick(ctx);
  if (isCompleted(s)) root_->reset();  // the driver's rule after a finished root
  if (command.body == MotionCommand::Body::Velocity) {
    maxCommandedSpeed = std::max(maxCommandedSpeed, command.velocity.norm());
    maxCommandedTurn = std::max(maxCommandedTurn, std::abs(command.turnRate));
  }
  return s;
}

Status SkillHarness::step() {
  sim2d::toWorldModel(sim, 0, number, world, &ballFilter_);
  Status s = tickOnce(sim.time(), cycle_ == 0 ? 0.0 : sim.dt(), &world);
  sim.setCommand(0, number - 1, command);
  sim.step();
  return s;
}

Status SkillHarness::runFor(double seconds) {
  const double end = sim.time() + seconds;
  Status s = Status::Idle;
  while (sim.time() < end) {
    s = step();
    if (isCompleted(s)) return s;
  }
  return s;
}

Status SkillHarness::tickWorld() { return tickOnce(world.time, 0.1, &world); }
Status SkillHarness::tickWithoutWorld() { return tickOnce(world.time, 0.1, nullptr); }

}  // namespace libero::skills::test
