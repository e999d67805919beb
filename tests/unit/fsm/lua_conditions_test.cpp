// Lua transition conditions (if="..."). They run once the Lua script compiler is in the build;
// until then each test returns early with a warning.
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

bool luaAvailable() {
  Fixture f;
  return f.load(doc(R"(<BehaviorTree ID="M"><Act _skipIf="false"/></BehaviorTree>)"));
}

#define REQUIRE_LUA()                                         \
  if (!luaAvailable()) {                                      \
    WARN("scripts are not available in this build: skipped"); \
    return;                                                   \
  }

}  // namespace

TEST_CASE("Lua conditions read blackboard keys and the built-ins", "[fsm][lua]") {
  REQUIRE_LUA();
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <CommonTransition><Goto state="penalized" if="penalized"/></CommonTransition>
    <InitialState name="search"><Transition><Goto state="approach" if="ball_seen"/></Transition></InitialState>
    <State name="approach"><Transition><Goto state="search" if="not ball_seen and state_time > 3"/></Transition></State>
    <State name="penalized"/>
  </StateMachine>)"));
  f.blackboard->set(f.schema.find("penalized"), false);
  f.blackboard->set(f.schema.find("ball_seen"), true);
  f.tick();
  CHECK(f.root().detail() == "approach");
  f.blackboard->set(f.schema.find("ball_seen"), false);
  f.ctx.time = 2;
  f.tick();
  CHECK(f.root().detail() == "approach");
  f.ctx.time = 4;
  f.tick();
  CHECK(f.root().detail() == "search");
  f.blackboard->set(f.schema.find("penalized"), true);
  f.tick();
  CHECK(f.root().detail() == "penalized");
}

TEST_CASE("Lua scripts can assign state variables", "[fsm][lua]") {
  REQUIRE_LUA();
  Fixture f;
  LOAD(f, doc(R"(<StateMachine ID="M">
    <Variable name="tries" type="int" init="0"/>
    <InitialState name="a"><Transition><Goto state="b" if="tries >= 3"/></Transition>
      <Action><Script code="tries = tries + 1"/></Action></InitialState>
    <State name="b"/>
  </StateMachine>)"));
  for (int i = 0; i < 4; ++i) f.tick();
  CHECK(f.root().detail() == "b");
}

TEST_CASE("Lua conditions report unknown names at the attribute", "[fsm][lua][errors]") {
  REQUIRE_LUA();
  Fixture f;
  CHECK_FALSE(f.load(doc(R"(<StateMachine ID="M">
    <InitialState name="a"><Transition><Goto state="a" if="stat_time > 1"/></Transition></InitialState>
  </StateMachine>)")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:3:56"));
  CHECK_THAT(
      f.diag.str(),
      Catch::Contains("unknown name 'stat_time' in 'stat_time > 1' (did you mean 'state_time'?)"));
}
