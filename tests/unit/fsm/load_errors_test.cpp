// Every load error of a state machine names file:line:col and what was expected.
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

// Builds and returns the diagnostics (the build must fail).
std::string errors(const std::string& body, const std::string& main = "M") {
  Fixture f;
  bool ok = f.load(doc(body, main));
  CHECK_FALSE(ok);
  return f.diag.str();
}

}  // namespace

// Line 1 of each document is <root>; the body starts on line 2.

TEST_CASE("Load error: a goto to an unknown state, with did-you-mean", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="search"><Transition><Goto state="aproach"/></Transition></InitialState>
  <State name="approach"/>
</StateMachine>)");
  CHECK_THAT(e,
             Catch::Contains("test.xml:3:49: error: unknown state 'aproach' in state machine 'M'"));
  CHECK_THAT(e, Catch::Contains("did you mean 'approach'?"));
}

TEST_CASE("Load error: no initial state", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <State name="a"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:2:1: error: state machine 'M' has no <InitialState>"));
}

TEST_CASE("Load error: two initial states", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"/>
  <InitialState name="b"/>
</StateMachine>)");
  CHECK_THAT(
      e, Catch::Contains("test.xml:4:3: error: state machine 'M' has a second <InitialState> 'b'"));
  CHECK_THAT(e, Catch::Contains("the first is 'a' at test.xml:3:3"));
}

TEST_CASE("Load error: duplicate state names", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"/>
  <State name="a"/>
</StateMachine>)");
  CHECK_THAT(
      e, Catch::Contains("test.xml:4:10: error: duplicate state name 'a' in state machine 'M'"));
  CHECK_THAT(e, Catch::Contains("first declared at test.xml:3:3"));
}

TEST_CASE("Load error: an unknown option or skill in an action", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"><Action><SubTree ID="SerchBall"/><Stnd/></Action></InitialState>
</StateMachine>
<StateMachine ID="SearchBall"><InitialState name="s"/></StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:34: error: unknown tree 'SerchBall'"));
  CHECK_THAT(e, Catch::Contains("did you mean 'SearchBall'?"));
  CHECK_THAT(e, Catch::Contains("test.xml:3:59: error: unknown node 'Stnd'"));
}

TEST_CASE("Load error: a missing required argument is reported at the call site", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"><Action><SubTree ID="Approach"/></Action></InitialState>
</StateMachine>
<StateMachine ID="Approach">
  <Argument name="speed" type="double"/>
  <InitialState name="s"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:34: error: <SubTree ID=\"Approach\"> is missing the "
                                "required argument 'speed' (double)"));
  CHECK_THAT(e, Catch::Contains("declared at test.xml:6:3"));
}

TEST_CASE("Load error: an argument literal of the wrong type", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"><Action><SubTree ID="Approach" speed="fast"/></Action></InitialState>
</StateMachine>
<StateMachine ID="Approach">
  <Argument name="speed" type="double" default="0.5"/>
  <InitialState name="s"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:57: error: 'fast' is not a valid double"));
}

TEST_CASE("Load error: a default of the wrong type", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <Argument name="speed" type="double" default="quick"/>
  <InitialState name="a"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:40: error: 'quick' is not a valid double for the "
                                "default of argument 'speed'"));
}

TEST_CASE("Load error: recursion between options", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"><Action><SubTree ID="B"/></Action></InitialState>
</StateMachine>
<StateMachine ID="B">
  <InitialState name="b"><Action><SubTree ID="M"/></Action></InitialState>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:6:34: error: cyclic reference: M -> B -> M"));
}

TEST_CASE("Load error: unknown elements, attributes and types", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <Varible name="x" type="int"/>
  <Variable name="y" type="integer"/>
  <InitialState name="a" kind="x"><Transition><Goto state="a" if="action_done"><Check/></Goto></Transition></InitialState>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:3: error: <Varible> is not an element of a "
                                "<StateMachine> (did you mean 'Variable'?)"));
  CHECK_THAT(e, Catch::Contains("test.xml:4:22: error: unknown type 'integer'"));
  CHECK_THAT(e, Catch::Contains("test.xml:5:26: error: <InitialState> has no attribute 'kind'"));
  CHECK_THAT(e, Catch::Contains("error: <Goto> has both an if attribute and a condition node"));
}

TEST_CASE("Load error: a name declared twice, or shadowing a built-in", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <Argument name="n" type="int" default="1"/>
  <Variable name="n" type="int"/>
  <Variable name="state_time" type="double"/>
  <InitialState name="a"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:4:3: error: 'n' is declared twice in state machine 'M' "
                                "(first declared at test.xml:3:3)"));
  CHECK_THAT(e, Catch::Contains("test.xml:5:3: error: 'state_time' is declared twice in state "
                                "machine 'M' ('state_time' is a built-in symbol)"));
}

TEST_CASE("Load error: a constant naming an unknown parameter without a default", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <Constant name="d" type="double" param="striker.kick_dist"/>
  <InitialState name="a"/>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains("test.xml:3:36: error: unknown parameter 'striker.kick_dist'"));
}

TEST_CASE("Load error: SelectOption lists state machines only", "[fsm][errors]") {
  std::string e = errors(R"(<StateMachine ID="M">
  <InitialState name="a"><Action><SelectOption><Act name="A"/></SelectOption></Action></InitialState>
</StateMachine>)");
  CHECK_THAT(e, Catch::Contains(
                    "test.xml:3:48: error: <SelectOption> lists state machines only, found <Act>"));
}

TEST_CASE("A state without an action is fine", "[fsm][errors]") {
  Fixture f;
  LOAD(
      f,
      doc(R"(<StateMachine ID="M"><InitialState name="a"/><TargetState name="done"/></StateMachine>)"));
  CHECK(f.tick() == Status::Running);
}
