// The option writes a built-in symbol only when the program reads it, and copies an argument
// only when its source or its local entry changed (docs/state-machines.md, "Performance").
#include <catch2/catch.hpp>

#include "fsm_test_support.hpp"

using namespace libero;
using namespace libero::test;

TEST_CASE("A built-in symbol that nothing reads is declared but not written", "[fsm][builtins]") {
  Fixture f;
  // Native conditions read the option's clock directly, not the blackboard.
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="b" if="state_time >= 1"/></Transition></InitialState>
    <State name="b"><Transition><Goto state="a" if="action_done"/></Transition></State>
  </StateMachine>)"));
  f.ctx.time = 0;
  f.tick();
  f.ctx.time = 1;
  f.tick();
  CHECK(activationGraph(f.root())[0].state == "b");  // the native condition still works
  for (const char* key :
       {"M/$/state_time", "M/$/option_time", "M/$/action_done", "M/$/action_aborted"}) {
    INFO(key);
    const SlotId slot = f.schema.find(key);
    REQUIRE(slot != kNoSlot);
    CHECK_FALSE(f.blackboard->has(slot));
    CHECK(f.blackboard->writeCount(slot) == 0);
  }
}

TEST_CASE("A built-in symbol read by a port is written every call", "[fsm][builtins]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Action><Copy in="{option_time}" out="{@seen}"/></Action></InitialState>
  </StateMachine>)"));
  f.ctx.time = 0;
  f.tick();
  f.ctx.time = 0.5;
  f.tick();
  CHECK(number(f, "seen") == Approx(1.5));
  CHECK(f.blackboard->writeCount(f.schema.find("M/$/option_time")) == 2);
  CHECK_FALSE(f.blackboard->has(f.schema.find("M/$/state_time")));  // read by nobody
}

TEST_CASE("An argument is copied again only when its source or its local entry was written",
          "[fsm][arguments]") {
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Action><SubTree ID="Sub" speed="{@s}"/></Action></InitialState>
  </StateMachine>
  <StateMachine ID="Sub">
    <Argument name="speed" type="double" default="0.5"/>
    <InitialState name="s"><Action><Copy in="{speed}" out="{@out}"/></Action></InitialState>
  </StateMachine>)"));
  const SlotId source = f.schema.find("s");
  const SlotId local = f.schema.find("M/a/Sub/$/speed");
  REQUIRE(source != kNoSlot);
  REQUIRE(local != kNoSlot);
  f.tick();  // s holds nothing: the default
  CHECK(number(f, "out") == Approx(1.5));
  const std::uint32_t writes = f.blackboard->writeCount(local);
  f.tick();
  f.tick();
  CHECK(f.blackboard->writeCount(local) == writes);  // nothing changed: no copy
  CHECK(number(f, "out") == Approx(1.5));
  f.blackboard->set(source, 2.0);
  f.tick();
  CHECK(number(f, "out") == Approx(3.0));  // the source changed: copied
  f.blackboard->set(local, 9.0);           // someone overwrote the local entry
  f.tick();
  CHECK(number(f, "out") == Approx(3.0));  // copied again from the source
}
