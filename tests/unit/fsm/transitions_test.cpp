// The per-call protocol of an option (reference/cabsl-semantics.md §3), rule by rule.
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

using namespace libero;
using namespace libero::test;

TEST_CASE(
    "Status mapping: RUNNING in initial and normal states, SUCCESS in a target state, FAILURE in "
    "an aborted state",
    "[fsm][status]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="n"><Check name="toN"/></Goto></Transition></InitialState>
    <State name="n"><Transition><Goto state="t"><Check name="toT"/></Goto></Transition></State>
    <TargetState name="t"><Transition><Goto state="x"><Check name="toX"/></Goto></Transition></TargetState>
    <AbortedState name="x"/>
  </StateMachine>)"));
  f.script("toN", {Status::Failure, Status::Success});
  f.script("toT", {Status::Success});
  f.script("toX", {Status::Failure, Status::Success});
  CHECK(f.tick() == Status::Running);  // a
  CHECK(f.root().detail() == "a");
  CHECK(f.tick() == Status::Running);  // n
  CHECK(f.root().detail() == "n");
  CHECK(f.tick() == Status::Success);  // t
  CHECK(f.tick() == Status::Success);  // stays in t, its action and transition still run
  CHECK(f.tick() == Status::Failure);  // x
  CHECK(f.root().detail() == "x");
}

TEST_CASE("A goto runs the new state's action in the same cycle, but not its transition",
          "[fsm][goto]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b"/></Transition><Action><Act name="A"/></Action></InitialState>
    <State name="b"><Transition><Goto state="c"><Check name="bc"/></Goto></Transition><Action><Act name="B"/></Action></State>
    <State name="c"/>
  </StateMachine>)"));
  f.tick();
  CHECK(f.root().detail() == "b");
  CHECK(f.journal.str() == "start:B");  // a's action did not run; b's transition was not evaluated
  f.tick();
  CHECK(f.root().detail() == "c");
  CHECK(f.journal.str() == "start:B check:bc");
}

TEST_CASE("At most one transition per call", "[fsm][goto]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"><Transition><Goto state="c"/></Transition></State>
    <State name="c"><Transition><Goto state="a"/></Transition></State>
  </StateMachine>)"));
  std::string seen;
  for (int i = 0; i < 4; ++i) {
    f.tick();
    seen += f.root().detail();
  }
  CHECK(seen == "bcab");
}

TEST_CASE(
    "The common transition runs first; any goto in it, even to the current state, skips the "
    "state's own transition",
    "[fsm][common]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <CommonTransition><Goto state="a"><Check name="common"/></Goto></CommonTransition>
    <InitialState name="a"><Transition><Goto state="b"><Check name="own"/></Goto></Transition></InitialState>
    <State name="b"/>
  </StateMachine>)"));
  f.script("common", {Status::Success, Status::Failure});
  f.tick();
  CHECK(f.root().detail() == "a");
  CHECK(f.journal.str() == "check:common");  // the self-goto skipped `own`
  f.tick();
  CHECK(f.root().detail() == "b");
  CHECK(f.journal.str() == "check:common check:common check:own");
}

TEST_CASE("The common transition overrides every state", "[fsm][common]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <CommonTransition><Goto state="penalized"><Check name="penalized"/></Goto></CommonTransition>
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"><Action><Act name="B"/></Action></State>
    <AbortedState name="penalized"><Transition><Goto state="a"><Check name="unpenalized"/></Goto></Transition></AbortedState>
  </StateMachine>)"));
  f.script("penalized", {Status::Failure, Status::Failure, Status::Success, Status::Failure});
  f.script("B", {Status::Running});
  f.script("unpenalized", {Status::Success});
  f.tick();
  f.tick();
  CHECK(f.root().detail() == "b");
  CHECK(f.tick() == Status::Failure);
  CHECK(f.root().detail() == "penalized");
  CHECK(f.journal.count("halt:B") == 1);  // leaving b stopped its running action
  f.tick();
  CHECK(f.root().detail() == "a");
}

TEST_CASE("The first matching goto wins", "[fsm][goto]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition>
      <Goto state="b"><Check name="c1"/></Goto>
      <Goto state="c"><Check name="c2"/></Goto>
      <Goto state="d"><Check name="c3"/></Goto>
    </Transition></InitialState>
    <State name="b"/><State name="c"/><State name="d"/>
  </StateMachine>)"));
  f.script("c1", {Status::Failure});
  f.tick();
  CHECK(f.root().detail() == "c");
  CHECK(f.journal.str() == "check:c1 check:c2");
}

TEST_CASE("A self-goto keeps state_time", "[fsm][time]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition>
      <Goto state="b" if="state_time >= 2"/>
      <Goto state="a"/>
    </Transition></InitialState>
    <State name="b"/>
  </StateMachine>)"));
  for (double t : {0.0, 1.0}) {
    f.ctx.time = t;
    f.tick();
    CHECK(f.root().detail() == "a");
  }
  f.ctx.time = 2.0;
  f.tick();
  CHECK(f.root().detail() == "b");
}

TEST_CASE("state_time and option_time are seconds of the platform clock", "[fsm][time]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="state_time >= 1"/></Transition></InitialState>
    <State name="b"/>
  </StateMachine>)"));
  f.ctx.time = 10.0;
  f.tick();
  f.ctx.time = 10.5;
  f.tick();
  auto g = activationGraph(f.root());
  REQUIRE(g.size() == 1);
  CHECK(g[0].state == "a");
  CHECK(g[0].stateTime == Approx(0.5));
  f.ctx.time = 11.0;
  f.tick();
  g = activationGraph(f.root());
  CHECK(g[0].state == "b");
  CHECK(g[0].stateTime == Approx(0.0));
  CHECK(g[0].optionTime == Approx(1.0));
  f.ctx.time = 12.5;
  f.tick();
  g = activationGraph(f.root());
  CHECK(g[0].stateTime == Approx(1.5));
  CHECK(g[0].optionTime == Approx(2.5));
}

TEST_CASE("Built-ins are option-local blackboard keys written before the transitions",
          "[fsm][builtins]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="state_time >= 2"/></Transition>
      <Action><Copy in="{state_time}" out="{@seen_state}"/><Copy in="{option_time}" out="{@seen_option}"/></Action>
    </InitialState>
    <State name="b"><Action><Copy in="{state_time}" out="{@seen_state}"/><Copy in="{option_time}" out="{@seen_option}"/></Action></State>
  </StateMachine>)"));
  CHECK(f.schema.find("M/$/state_time") != kNoSlot);
  CHECK(f.schema.find("M/$/action_done") != kNoSlot);
  f.ctx.time = 0;
  f.tick();
  f.ctx.time = 1.5;
  f.tick();
  CHECK(number(f, "seen_state") == Approx(2.5));  // Copy adds 1
  f.ctx.time = 2.0;
  f.tick();  // goto b: b's action sees state_time 0
  CHECK(number(f, "seen_state") == Approx(1.0));
  CHECK(number(f, "seen_option") == Approx(3.0));
}

TEST_CASE("action_done: the last node of the previous call's action succeeded", "[fsm][builtins]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="action_done"/></Transition>
      <Action><Act name="A"/></Action></InitialState>
    <State name="b"/>
  </StateMachine>)"));
  f.script("A", {Status::Running, Status::Running, Status::Success});
  f.tick();
  f.tick();
  f.tick();  // A succeeds in this call; the transition saw the previous call's RUNNING
  CHECK(f.root().detail() == "a");
  f.tick();
  CHECK(f.root().detail() == "b");
}

TEST_CASE("action_aborted: the last node of the previous call's action failed", "[fsm][builtins]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition>
      <Goto state="done" if="action_done"/><Goto state="failed" if="action_aborted"/>
    </Transition><Action><Act name="Ignored"/><Act name="A"/></Action></InitialState>
    <State name="done"/><State name="failed"/>
  </StateMachine>)"));
  f.script("Ignored", {Status::Success});  // not the last node: does not count
  f.script("A", {Status::Failure});
  f.tick();
  f.tick();
  CHECK(f.root().detail() == "failed");
}

TEST_CASE("action_done of a sub-option: it is in a target state, seen one cycle later",
          "[fsm][builtins]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="action_done"/></Transition>
      <Action><SubTree ID="Sub"/></Action></InitialState>
    <State name="b"/>
  </StateMachine>
  <StateMachine ID="Sub">
    <InitialState name="s0"><Transition><Goto state="t"><Check name="subDone"/></Goto></Transition></InitialState>
    <TargetState name="t"/>
  </StateMachine>)"));
  f.script("subDone", {Status::Failure, Status::Success});
  f.tick();
  f.tick();  // Sub enters t
  CHECK(f.root().detail() == "a");
  f.tick();
  CHECK(f.root().detail() == "b");
}

TEST_CASE(
    "No inheritance: an option that calls nothing has action_done false even after a finished "
    "sibling",
    "[fsm][builtins][difference]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Action><SubTree ID="Done"/><SubTree ID="Leaf"/></Action></InitialState>
  </StateMachine>
  <StateMachine ID="Done"><InitialState name="s"><Transition><Goto state="t"/></Transition></InitialState><TargetState name="t"/></StateMachine>
  <StateMachine ID="Leaf">
    <InitialState name="waiting"><Transition><Goto state="inherited" if="action_done"/></Transition></InitialState>
    <State name="inherited"/>
  </StateMachine>)"));
  for (int i = 0; i < 3; ++i) f.tick();
  auto g = activationGraph(f.root());
  REQUIRE(find(g, "Done"));
  REQUIRE(find(g, "Leaf"));
  CHECK(find(g, "Done")->state == "t");
  CHECK(find(g, "Leaf")->state == "waiting");  // CABSL would have moved to `inherited`
}

TEST_CASE("Transitions are traced with the condition's text", "[fsm][trace]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="state_time >= 0"/></Transition></InitialState>
    <State name="b"><Transition><Goto state="c"><Check name="ball_lost"/></Goto><Goto state="b"/></Transition></State>
    <State name="c"/>
  </StateMachine>)"));
  f.script("ball_lost", {Status::Failure, Status::Success});
  TransitionLog log;
  f.ctx.trace = &log;
  for (int i = 0; i < 4; ++i) f.tick();
  REQUIRE(log.lines.size() == 2);  // the self-goto of b is not a change of state
  CHECK(log.lines[0] == "M: a -> b (state_time >= 0)");
  CHECK(log.lines[1] == "M: b -> c (ball_lost)");
}
