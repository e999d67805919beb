// Director flags: computed from blackboard keys each tick, written to the robot's blackboard,
// kept from chattering by hysteresis (on/off) or a minimum hold time.
#include <libero/expression.hpp>

#include "tactics_support.hpp"

using namespace libero;
using libero::test::TacticsRig;

TEST_CASE("a when-flag follows its condition and is a robot-scope bool entry",
          "[params][director]") {
  TacticsRig rig;
  rig.schema.declare("desperate_input", ValueType::Bool, Scope::World);
  rig.mustLoad(
      "director:\n  flags:\n    isDesperate: {when: desperate_input}\n    calm: \"not "
      "isDesperate\"\n");
  SlotId slot = rig.schema.find("isDesperate");
  REQUIRE(slot != kNoSlot);
  CHECK(rig.schema.info(slot).scope == Scope::Robot);
  CHECK(rig.schema.info(slot).type == ValueType::Bool);
  rig.set("desperate_input", Value(false));
  rig.compose(0.0);
  CHECK_FALSE(rig.flag("isDesperate"));
  CHECK(rig.flag("calm"));  // reads the flag above it, this tick's value
  rig.set("desperate_input", Value(true));
  rig.compose(0.1);
  CHECK(rig.flag("isDesperate"));
  CHECK_FALSE(rig.flag("calm"));
}

TEST_CASE("hold: a flag stays in a state at least hold seconds before it changes again",
          "[params][director]") {
  TacticsRig rig;
  rig.schema.declare("in", ValueType::Bool, Scope::World);
  rig.mustLoad("director:\n  flags:\n    f: {when: in, hold: 2.0}\n");
  // (time, input, expected flag)
  const std::vector<std::tuple<double, bool, bool>> steps = {
      {0.0, true, true},    // the first change is immediate
      {0.5, false, true},   // held: changed at 0.0
      {1.5, false, true},   // still held
      {2.0, false, false},  // 2 s after the change: follows the input
      {2.5, true, false},   // held again (changed at 2.0)
      {3.0, false, false},  // input back to false before the hold ended: no change at all
      {4.5, true, true},    // hold over: follows
  };
  for (const auto& [t, in, expected] : steps) {
    rig.set("in", Value(in));
    rig.compose(t);
    INFO("t=" << t);
    CHECK(rig.flag("f") == expected);
  }
}

TEST_CASE("hysteresis: on: turns the flag on, off: turns it off, in between it keeps its state",
          "[params][director]") {
  TacticsRig rig;
  rig.schema.declare("go", ValueType::Bool, Scope::World);
  rig.schema.declare("stop", ValueType::Bool, Scope::World);
  rig.mustLoad("director:\n  flags:\n    counter: {on: go, off: stop}\n");
  auto step = [&](bool go, bool stop) {
    rig.set("go", Value(go));
    rig.set("stop", Value(stop));
    rig.compose(0);
    return rig.flag("counter");
  };
  CHECK_FALSE(step(false, false));
  CHECK(step(true, false));
  CHECK(step(false, false));  // neither holds: stays on
  CHECK_FALSE(step(false, true));
  CHECK_FALSE(step(false, false));  // neither holds: stays off
}

TEST_CASE("hysteresis evaluates only the condition of the other state", "[params][director]") {
  TacticsRig rig;
  rig.schema.declare("go", ValueType::Bool, Scope::World);
  rig.schema.declare("stop", ValueType::Bool, Scope::World);
  rig.mustLoad("director:\n  flags:\n    counter: {on: go, off: stop}\n");
  auto step = [&](bool go, bool stop) {
    rig.set("go", Value(go));
    rig.set("stop", Value(stop));
    rig.compose(0);
    return rig.flag("counter");
  };
  CHECK_FALSE(step(false, true));
  CHECK(step(true, true));          // while off only on: is looked at
  CHECK_FALSE(step(true, true));    // on: off: holds -> off
  CHECK(step(true, false));         // off and on: holds -> on
  CHECK(step(false, false));        // stays on
  CHECK_FALSE(step(false, true));   // off: holds -> off
  CHECK_FALSE(step(false, false));  // stays off
}

TEST_CASE("hysteresis with hold: the state also lasts at least hold seconds",
          "[params][director]") {
  TacticsRig rig;
  rig.schema.declare("go", ValueType::Bool, Scope::World);
  rig.schema.declare("stop", ValueType::Bool, Scope::World);
  rig.mustLoad("director:\n  flags:\n    counter: {on: go, off: stop, hold: 1.0}\n");
  rig.set("go", Value(true));
  rig.set("stop", Value(true));
  rig.compose(0.0);
  CHECK(rig.flag("counter"));
  rig.compose(0.5);
  CHECK(rig.flag("counter"));  // off: holds but the hold has not ended
  rig.compose(1.0);
  CHECK_FALSE(rig.flag("counter"));
}

TEST_CASE("every flag is traced every tick", "[params][director]") {
  TacticsRig rig;
  rig.mustLoad("director:\n  flags:\n    a: {when: true}\n    b: {when: false}\n");
  rig.compose(0);
  rig.compose(1);
  REQUIRE(rig.trace.flags.size() == 4);
  CHECK(rig.trace.flags[0].name == "a");
  CHECK(rig.trace.flags[0].value == Value(true));
  CHECK(rig.trace.flags[1].name == "b");
  CHECK(rig.trace.flags[3].value == Value(false));
}

TEST_CASE("a forced flag is no longer evaluated", "[params][director]") {
  TacticsRig rig;
  rig.mustLoad("director:\n  flags:\n    a: {when: false}\n");
  REQUIRE(rig.composer->forceFlag("a", true));
  CHECK_FALSE(rig.composer->forceFlag("nope", true));
  rig.compose(0);
  CHECK(rig.flag("a"));
}

TEST_CASE("a flag script that fails keeps the flag's value and is traced", "[params][director]") {
  TacticsRig rig;
  bool fail = false;
  rig.scripts.define("time_left < 60", {"time_left"}, [&](const std::vector<double>& v) -> double {
    if (fail) throw ScriptError({"tactics.yaml", 3, 18}, "boom");
    return v[0] < 60;
  });
  rig.mustLoad("director:\n  flags:\n    late: {when: \"time_left < 60\"}\n");
  rig.set("time_left", Value(30.0));
  rig.compose(0);
  CHECK(rig.flag("late"));
  fail = true;
  rig.set("time_left", Value(300.0));
  rig.compose(1);
  CHECK(rig.flag("late"));
  REQUIRE(rig.trace.errors.size() == 1);
  CHECK_THAT(rig.trace.errors[0], Catch::Contains("boom"));
}
