// A 6-option, 15-state soccer state machine (Root -> PlaySoccer -> {SearchBall, ApproachBall,
// Kick} -> SetMotion, with a common transition) against a scripted world: the loop changes
// blackboard flags so that the machine changes state every few dozen cycles. Conditions are
// condition nodes and native built-in conditions (no Lua). Reports ns per cycle and heap
// allocations per cycle (global operator new counter), and a behaviour-tree baseline with a
// similar number of node ticks measured in the same run.
#include <benchmark/benchmark.h>
#include <libero/loader.hpp>
#include <libero/program.hpp>

#include "support/heap_count.hpp"

#include <cstdio>
#include <cstdlib>

using namespace libero;

namespace {

// SUCCESS when the bool input differs from `negate`.
class Flag final : public SyncSkill {
 public:
  explicit Flag(NodeConfig& c)
      : SyncSkill(c), value_(c.input<bool>("value")), negate_(c.input<bool>("negate")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    return value_.get(ctx) != negate_.get(ctx) ? Status::Success : Status::Failure;
  }
  Input<bool> value_, negate_;
};

class SetSpeed final : public SyncSkill {
 public:
  explicit SetSpeed(NodeConfig& c)
      : SyncSkill(c), speed_(c.input<double>("speed")), out_(c.output<double>("out")) {}

 private:
  Status evaluate(TickContext& ctx) override {
    out_.set(ctx, speed_.get(ctx));
    return Status::Success;
  }
  Input<double> speed_;
  Output<double> out_;
};

const char* kMachine = R"(<root BTCPP_format="4" main_tree_to_execute="Root">
<StateMachine ID="Root">
  <CommonTransition><Goto state="penalized"><Flag value="{@penalized}"/></Goto></CommonTransition>
  <InitialState name="start"><Transition><Goto state="playing"/></Transition></InitialState>
  <State name="playing"><Action><SubTree ID="PlaySoccer"/></Action></State>
  <AbortedState name="penalized"><Transition><Goto state="playing"/></Transition>
    <Action><SubTree ID="SetMotion" speed="0"/></Action></AbortedState>
</StateMachine>
<StateMachine ID="PlaySoccer">
  <InitialState name="search"><Transition><Goto state="approach"><Flag value="{@ball_seen}"/></Goto></Transition>
    <Action><SubTree ID="SearchBall"/></Action></InitialState>
  <State name="approach"><Transition>
      <Goto state="search"><Flag value="{@ball_seen}" negate="true"/></Goto>
      <Goto state="kick" if="action_done"/>
    </Transition><Action><SubTree ID="ApproachBall" speed="0.4"/></Action></State>
  <State name="kick"><Transition><Goto state="search" if="action_done"/></Transition>
    <Action><SubTree ID="Kick"/></Action></State>
</StateMachine>
<StateMachine ID="SearchBall">
  <InitialState name="turn"><Transition><Goto state="walk" if="state_time > 0.3"/></Transition>
    <Action><SubTree ID="SetMotion" speed="0.1"/></Action></InitialState>
  <State name="walk"><Transition><Goto state="turn" if="state_time > 0.5"/></Transition>
    <Action><SubTree ID="SetMotion" speed="0.3"/></Action></State>
</StateMachine>
<StateMachine ID="ApproachBall">
  <Argument name="speed" type="double" default="0.5"/>
  <InitialState name="walk"><Transition><Goto state="aligned"><Flag value="{@ball_close}"/></Goto></Transition>
    <Action><SubTree ID="SetMotion" speed="{speed}"/></Action></InitialState>
  <TargetState name="aligned"><Transition><Goto state="walk"><Flag value="{@ball_close}" negate="true"/></Goto></Transition>
    <Action><SubTree ID="SetMotion" speed="0.05"/></Action></TargetState>
</StateMachine>
<StateMachine ID="Kick">
  <InitialState name="prepare"><Transition><Goto state="kicked" if="state_time >= 0.2"/></Transition>
    <Action><SubTree ID="SetMotion" speed="0"/></Action></InitialState>
  <TargetState name="kicked"><Action><SubTree ID="SetMotion" speed="0"/></Action></TargetState>
</StateMachine>
<StateMachine ID="SetMotion">
  <Argument name="speed" type="double"/>
  <InitialState name="send"><Transition><Goto state="sent"/></Transition>
    <Action><SetSpeed speed="{speed}" out="{@command}"/></Action></InitialState>
  <TargetState name="sent"><Transition><Goto state="stopped" if="option_time > 1000"/></Transition>
    <Action><SetSpeed speed="{speed}" out="{@command}"/></Action></TargetState>
  <AbortedState name="stopped"/>
</StateMachine>
</root>)";

// Roughly the same leaf work as one cycle of the machine, as a plain tree.
const char* kTree =
    R"(<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T"><Sequence>
  <Flag value="{@penalized}" negate="true"/><Flag value="{@ball_seen}" negate="true"/>
  <Flag value="{@ball_close}" negate="true"/><Flag value="{@ball_close}" negate="true"/>
  <SetSpeed speed="0.3" out="{@command}"/>
</Sequence></BehaviorTree></root>)";

struct Robot {
  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> bb;
  Parameters values;
  MotionCommand motion;
  TickContext ctx;
  std::unique_ptr<Behavior> root;
  SlotId penalized, ballSeen, ballClose;

  explicit Robot(const char* xml) {
    registerBuiltinNodes(registry);
    registry.addSkill<Flag>({"Flag",
                             NodeCategory::Condition,
                             "bool flag",
                             {inputPort("value", ValueType::Bool),
                              inputPort("negate", ValueType::Bool, "", std::string("false"))},
                             {},
                             "bench",
                             0,
                             0});
    registry.addSkill<SetSpeed>(
        {"SetSpeed",
         NodeCategory::Action,
         "speed -> out",
         {inputPort("speed", ValueType::Double), outputPort("out", ValueType::Double)},
         {},
         "bench",
         0,
         0});
    Diagnostics diag;
    Document doc = readXml(xml, "bench.xml", diag);
    program = buildProgram(registry, schema, params, {doc}, "", diag);
    if (!program) {
      std::fprintf(stderr, "%s\n", diag.str().c_str());
      std::abort();
    }
    bb = std::make_unique<Blackboard>(schema);
    values = Parameters(params);
    root = program->instantiate();
    ctx.blackboard = bb.get();
    ctx.params = &values;
    ctx.motion = &motion;
    penalized = schema.find("penalized");
    ballSeen = schema.find("ball_seen");
    ballClose = schema.find("ball_close");
    if (penalized == kNoSlot || ballSeen == kNoSlot || ballClose == kNoSlot) std::abort();
  }

  // The scripted world: 100 Hz; the ball is seen for 60 of every 100 cycles and close for the
  // last 25 of those; a penalty of 20 cycles every 1000.
  void cycle() {
    const std::uint64_t i = ctx.cycle;
    const std::uint64_t phase = i % 100;
    bb->set(penalized, bool(i % 1000 >= 980));
    bb->set(ballSeen, bool(phase >= 40));
    bb->set(ballClose, bool(phase >= 75));
    ctx.time = static_cast<double>(i) * 0.01;
    Status s = root->tick(ctx);
    if (isCompleted(s)) root->reset();
    ++ctx.cycle;
  }
};

void run(benchmark::State& state, const char* xml) {
  Robot robot(xml);
  for (int i = 0; i < 2000; ++i) robot.cycle();  // warm-up: every state visited, strings sized
  const test::HeapCount heap;
  long cycles = 0;
  for (auto _ : state) {
    robot.cycle();
    ++cycles;
  }
  state.counters["allocs_per_cycle"] =
      static_cast<double>(heap.allocations()) / static_cast<double>(cycles);
  state.SetItemsProcessed(cycles);
}

void BM_StateMachine(benchmark::State& state) { run(state, kMachine); }
void BM_TreeBaseline(benchmark::State& state) { run(state, kTree); }

}  // namespace

BENCHMARK(BM_StateMachine);
BENCHMARK(BM_TreeBaseline);
BENCHMARK_MAIN();
