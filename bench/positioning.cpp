// Cost of the positioning skills per tick (docs/positioning.md). UtilityPosition scores the whole
// field grid every tick and must stay within ~20 µs; DefenderPosition (a few arithmetic
// operations) is the baseline of a skill tick through the engine.
#include <benchmark/benchmark.h>
#include <libero/behavior.hpp>
#include <libero/loader.hpp>
#include <libero/program.hpp>
#include <libero/world_keys.hpp>

#include "field_utility.hpp"
#include "skill_support.hpp"

#include <memory>
#include <stdexcept>

namespace {
using namespace libero;

WorldModel matchWorld() {
  WorldModel w;
  w.self = Pose2{0.5, -1.0, 0.3};
  w.ballSeen = true;
  w.ballAge = 0;
  w.ballField = {0.3, 0.4};
  const double opp[][2] = {{4.2, 0.0}, {2.5, 1.0}, {2.0, -1.2}, {0.8, 0.6}, {-1.0, 2.0}};
  int n = 1;
  for (const auto& o : opp) {
    PerceivedRobot r;
    r.number = n++;
    r.pose = Pose2{o[0], o[1], 0};
    w.opponents.push_back(r);
  }
  return w;
}

// One skill in a one-node tree, ticked like the engine loop does.
struct SkillTick {
  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> bb;
  Parameters values;
  MotionCommand motion;
  WorldModel world = matchWorld();
  WorldSlots slots;
  TickContext ctx;
  std::unique_ptr<Behavior> root;

  explicit SkillTick(const std::string& node) {
    registerBuiltinNodes(registry);
    positioning::registerPositioningSkills(registry);
    slots = declareWorldKeys(schema);
    Diagnostics diag;
    const Document doc = readXml(
        R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + node + "</BehaviorTree></root>",
        "bench.xml", diag);
    program = buildProgram(registry, schema, params, {doc}, {}, diag);
    if (!program) throw std::runtime_error(diag.str());
    bb = std::make_unique<Blackboard>(schema);
    values = Parameters(params);
    root = program->instantiate();
    ctx.blackboard = bb.get();
    ctx.params = &values;
    ctx.motion = &motion;
    ctx.world = &world;
  }
  void tick() {
    writeWorld(*bb, slots, world);
    benchmark::DoNotOptimize(root->tick(ctx));
    ++ctx.cycle;
  }
};

void BM_DefenderPositionTick(benchmark::State& state) {
  SkillTick s("<DefenderPosition/>");
  for (auto _ : state) s.tick();
}
BENCHMARK(BM_DefenderPositionTick);

void BM_UtilityPositionTick(benchmark::State& state) {
  SkillTick s("<UtilityPosition/>");
  for (auto _ : state) s.tick();
}
BENCHMARK(BM_UtilityPositionTick);

void BM_SelectPassTargetTick(benchmark::State& state) {
  SkillTick s("<SelectPassTarget/>");
  const double mates[][2] = {{2.0, -1.5}, {-1.5, 1.0}, {2.0, 1.5}, {-3.8, 0.0}};
  int n = 2;
  for (const auto& m : mates) {
    PerceivedRobot r;
    r.number = n++;
    r.teammate = true;
    r.pose = Pose2{m[0], m[1], 0};
    s.world.teammates.push_back(r);
  }
  for (auto _ : state) s.tick();
}
BENCHMARK(BM_SelectPassTargetTick);

// The grid alone (216 cells at 0.5 m, 5 opponents): what UtilityPosition adds to a tick.
void BM_UtilityGrid(benchmark::State& state) {
  const WorldModel w = matchWorld();
  positioning::FieldUtility u;
  const double step = static_cast<double>(state.range(0)) / 100.0;
  for (auto _ : state) {
    u.prepare(w, w.ballField, {});
    benchmark::DoNotOptimize(u.bestOnGrid(step));
  }
}
BENCHMARK(BM_UtilityGrid)->Arg(50)->Arg(40);

}  // namespace

BENCHMARK_MAIN();
