// Activation and reset (reference/cabsl-semantics.md §2-3), halting, SelectOption (§6), the
// activation graph (§7) and hot reload.
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

const char* kTwoStep = R"(<StateMachine ID="M">
    <Variable name="tries" type="double" init="10"/>
    <InitialState name="s0"><Transition><Goto state="s1"><Check name="go"/></Goto></Transition>
      <Action><Copy in="{tries}" out="{tries}"/></Action></InitialState>
    <State name="s1"><Action><Copy in="{tries}" out="{tries}"/></Action></State>
  </StateMachine>)";

}  // namespace

TEST_CASE(
    "An option not called in the previous cycle restarts in its initial state with fresh times and "
    "variables",
    "[fsm][reset]") {
  Fixture f;
  LOAD(f, doc(kTwoStep));
  f.script("go", {Status::Success, Status::Failure});
  f.ctx.time = 1;
  f.tick();  // cycle 0: s0 -> s1, tries 11
  f.ctx.time = 2;
  f.tick();  // cycle 1: tries 12
  CHECK(f.root().detail() == "s1");
  CHECK(number(f, "M/$/tries") == Approx(12));
  ++f.ctx.cycle;  // cycle 2: the option is not called
  f.ctx.time = 4;
  f.tick();  // cycle 3: restart in s0; `go` now fails
  CHECK(f.root().detail() == "s0");
  CHECK(number(f, "M/$/tries") == Approx(11));
  auto g = activationGraph(f.root());
  CHECK(g[0].optionTime == Approx(0));
}

TEST_CASE("Consecutive cycles count as consecutive whatever the clock says", "[fsm][reset]") {
  Fixture f;
  LOAD(f, doc(kTwoStep));
  f.script("go", {Status::Success, Status::Failure});
  f.ctx.time = 12;
  f.tick();
  f.ctx.time = 20;
  f.tick();
  CHECK(f.root().detail() == "s1");
  CHECK(activationGraph(f.root())[0].optionTime == Approx(8));
}

TEST_CASE("State variables persist across the cycles of one activation", "[fsm][variables]") {
  Fixture f;
  LOAD(f, doc(kTwoStep));
  f.script("go", {Status::Failure});
  for (int i = 0; i < 5; ++i) f.tick();
  CHECK(number(f, "M/$/tries") == Approx(15));
}

TEST_CASE("halt halts the running action's nodes and resets to the initial state", "[fsm][halt]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"><Action><Act name="B"/></Action></State>
  </StateMachine>)"));
  f.script("B", {Status::Running});
  f.tick();
  f.tick();
  CHECK(f.root().detail() == "b");
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:B run:B halt:B");
  CHECK(f.root().detail() == "a");
  CHECK(f.root().status() == Status::Idle);
}

TEST_CASE("A tree parent that stops an option halts its action", "[fsm][halt]") {
  Fixture f;
  LOAD(
      f,
      doc(R"(<BehaviorTree ID="T"><Sequence><SubTree ID="M"/><Act name="After"/></Sequence></BehaviorTree>
  <StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"><Action><Act name="B"/></Action></State>
  </StateMachine>)",
          "T"));
  f.script("B", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:B halt:B");
}

TEST_CASE("A state's action can run a tree, and a tree leaf can be a state machine",
          "[fsm][nesting]") {
  Fixture f;
  LOAD(
      f,
      doc(R"(<BehaviorTree ID="T"><Sequence><Act name="Before"/><SubTree ID="M"/></Sequence></BehaviorTree>
  <BehaviorTree ID="Inner"><Sequence><Act name="I1"/><Act name="I2"/></Sequence></BehaviorTree>
  <StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="t" if="action_done"/></Transition>
      <Action><SubTree ID="Inner"/></Action></InitialState>
    <TargetState name="t"/>
  </StateMachine>)",
          "T"));
  CHECK(f.tick() == Status::Running);  // Inner succeeds; M sees it next cycle
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:Before start:I1 start:I2");  // t has no action
}

// ---- SelectOption ---------------------------------------------------------------------------

namespace {

const char* kSelect = R"(<StateMachine ID="M">
    <InitialState name="a"><Action><SelectOption><SubTree ID="O1"/><SubTree ID="O2"/><SubTree ID="O3"/></SelectOption></Action></InitialState>
  </StateMachine>
  <StateMachine ID="O1">
    <InitialState name="i1"><Transition><Goto state="x1"><Check name="c1"/></Goto></Transition><Action><Act name="I1"/></Action></InitialState>
    <State name="x1"><Action><Act name="X1"/></Action></State>
  </StateMachine>
  <StateMachine ID="O2">
    <InitialState name="i2"><Transition><Goto state="x2"><Check name="c2"/></Goto></Transition></InitialState>
    <State name="x2"><Action><Act name="X2"/></Action></State>
  </StateMachine>
  <StateMachine ID="O3">
    <InitialState name="i3"><Transition><Goto state="x3"><Check name="c3"/></Goto></Transition></InitialState>
    <State name="x3"/>
  </StateMachine>)";

}  // namespace

TEST_CASE(
    "SelectOption calls the options in order and stops at the first that leaves its initial state",
    "[fsm][select]") {
  Fixture f;
  LOAD(f, doc(kSelect));
  f.script("c1", {Status::Failure});
  f.script("I1", {Status::Running});
  f.script("X2", {Status::Running});
  f.tick();
  // O1 refused but its initial state's action ran; O2 accepted; O3 was not called.
  CHECK(f.journal.str() == "check:c1 start:I1 check:c2 start:X2");
  auto g = activationGraph(f.root());
  REQUIRE(g.size() == 3);
  CHECK(g[1].option == "O1");
  CHECK(g[1].state == "i1");
  CHECK(g[1].depth == 2);
  CHECK(g[2].option == "O2");
  CHECK(g[2].state == "x2");
}

TEST_CASE("A refusing option restarts fresh on its next call", "[fsm][select]") {
  Fixture f;
  LOAD(f, doc(kSelect));
  f.script("c1", {Status::Failure});
  f.script("I1", {Status::Running});
  for (double t : {0.0, 1.0, 2.0}) {
    f.ctx.time = t;
    f.tick();
  }
  auto g = activationGraph(f.root());
  const ActivationEntry* o1 = find(g, "O1");
  const ActivationEntry* o2 = find(g, "O2");
  REQUIRE(o1);
  REQUIRE(o2);
  CHECK(o1->optionTime == Approx(0));  // never active: option_time stays 0
  CHECK(o2->optionTime == Approx(2));
  CHECK(f.journal.count("halt:I1") == 0);  // its initial action keeps running across refusals
  CHECK(f.journal.count("start:I1") == 1);
}

TEST_CASE("SelectOption stops an option it no longer calls", "[fsm][select]") {
  Fixture f;
  LOAD(f, doc(kSelect));
  f.script("c1", {Status::Failure, Status::Success});
  f.script("X2", {Status::Running});
  f.tick();  // O2 in x2
  f.tick();  // O1 accepts: O2 is not called and is halted
  CHECK(f.journal.count("halt:X2") == 1);
  auto g = activationGraph(f.root());
  CHECK(find(g, "O1"));
  CHECK(!find(g, "O2"));
}

TEST_CASE("SelectOption with every option refusing runs each initial action", "[fsm][select]") {
  Fixture f;
  LOAD(f, doc(kSelect));
  f.script("c1", {Status::Failure});
  f.script("c2", {Status::Failure});
  f.script("c3", {Status::Failure});
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "check:c1 start:I1 check:c2 check:c3");
}

// ---- arguments, constants ---------------------------------------------------------------------

TEST_CASE("Arguments come from call-site literals, keys or defaults, and are copied by value",
          "[fsm][arguments]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Action>
      <SubTree ID="Sub" speed="0.3" out="{@literal}"/>
      <SubTree ID="Sub" out="{@defaulted}"/>
      <SubTree ID="Sub" speed="{@s}" out="{@keyed}"/>
    </Action></InitialState>
  </StateMachine>
  <StateMachine ID="Sub">
    <Argument name="speed" type="double" default="0.5"/>
    <InitialState name="s"><Action><Copy in="{speed}" out="{speed}"/><Copy in="{speed}" out="{out}"/></Action></InitialState>
  </StateMachine>)"));
  f.blackboard->set(f.schema.find("s"), 2.0);
  f.tick();
  f.tick();
  CHECK(number(f, "literal") == Approx(2.3));  // 0.3 + 1 (the option's own write) + 1
  CHECK(number(f, "defaulted") == Approx(2.5));
  CHECK(number(f, "keyed") == Approx(4.0));
  CHECK(number(f, "s") == Approx(2.0));  // the caller's key is untouched
}

TEST_CASE("Constants come from a literal or from a parameter, read on activation",
          "[fsm][constants]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <Constant name="k" type="double" value="0.25"/>
    <Constant name="kick_distance" type="double" param="striker.kick_distance" value="0.7"/>
    <InitialState name="a"><Action><Copy in="{k}" out="{@k_out}"/><Copy in="{kick_distance}" out="{@p_out}"/></Action></InitialState>
  </StateMachine>)"));
  ParamId pid = f.params.find("striker.kick_distance");
  REQUIRE(pid != kNoParam);
  f.tick();
  CHECK(number(f, "k_out") == Approx(1.25));
  CHECK(number(f, "p_out") == Approx(1.7));
  f.values.set(pid, 2.0);
  f.tick();
  CHECK(number(f, "p_out") == Approx(1.7));  // constant while the option stays active
  ++f.ctx.cycle;
  f.tick();
  CHECK(number(f, "p_out") == Approx(3.0));  // re-read on the next activation
}

TEST_CASE(
    "The activation graph lists the options called this cycle with depth, state, times and "
    "arguments",
    "[fsm][graph]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <Variable name="n" type="int" init="3"/>
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"><Action><SubTree ID="Sub" speed="0.3"/><SubTree ID="Sub" name="Slow"/></Action></State>
  </StateMachine>
  <StateMachine ID="Sub">
    <Argument name="speed" type="double" default="0.5"/>
    <InitialState name="s"/>
  </StateMachine>)"));
  f.tick();
  auto g = activationGraph(f.root(), f.blackboard.get());
  REQUIRE(g.size() == 3);
  CHECK(g[0].option == "M");
  CHECK(g[0].depth == 1);
  CHECK(g[0].state == "b");
  CHECK(g[0].arguments == std::vector<std::string>{"n = 3"});
  CHECK(g[1].option == "Sub");
  CHECK(g[1].depth == 2);
  CHECK(g[1].path == "M/b/Sub");
  CHECK(g[1].arguments == std::vector<std::string>{"speed = 0.3"});
  CHECK(g[2].arguments.empty());  // the default is not listed, as in CABSL
  CHECK(f.root().detail() == "b");
}

TEST_CASE("adoptState keeps the state name and times of an option reloaded unchanged",
          "[fsm][reload]") {
  const std::string v1 = doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b"/></Transition></InitialState>
    <State name="b"/><State name="c"/>
  </StateMachine>)");
  Fixture f;
  LOAD(f, v1);
  f.ctx.time = 1;
  f.tick();
  f.ctx.time = 2;
  f.tick();
  auto fresh = f.program->instantiate();
  REQUIRE(fresh->adoptState(f.root()));
  CHECK(fresh->detail() == "b");
  auto g = activationGraph(*fresh);
  REQUIRE(g.size() == 1);
  CHECK(g[0].optionTime == Approx(1));

  Fixture renamed;  // a reload in which state b no longer exists
  LOAD(renamed, doc(R"(<StateMachine ID="M">
    <InitialState name="a"/><State name="c"/></StateMachine>)"));
  auto other = renamed.program->instantiate();
  CHECK_FALSE(other->adoptState(f.root()));
}
