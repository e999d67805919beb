// Composition: default -> role -> tuners in merge order -> range -> override, with the winner
// traced for every parameter that changed.
#include "tactics_support.hpp"

#include "support/heap_count.hpp"

using namespace libero;
using libero::test::TacticsRig;

namespace {

// Two flags set by hand (bool world entries), four parameters, tuners of every mode.
const char* kFile = R"(params:
  walk.max_speed: {default: 0.25, min: 0.05, max: 0.5, unit: m/s}
  defender.line_x: {default: -2.0, min: -4.5, max: 4.5, unit: m}
  striker.shoot_distance: {default: 2.0, min: 0.5, max: 6.0, unit: m}
  team.press_count: {type: int, default: 1, min: 0, max: 4}
  kick.style: {type: string, default: safe}
director:
  flags:
    a: {when: a_in}
    b: {when: b_in}
tuners:
  - name: LowA
    when: a
    priority: 1
    set: {defender.line_x: 0.5, walk.max_speed: {max: 0.3}}
  - name: HighB
    when: b
    priority: 9
    set: {defender.line_x: 1.5, walk.max_speed: {min: 0.2}, kick.style: power}
  - name: Finishing
    when: a
    set: {striker.shoot_distance: {sum: 1.5}, team.press_count: {blend: 4, weight: 0.4}}
)";

struct Rig : TacticsRig {
  Rig() {
    schema.declare("a_in", ValueType::Bool, Scope::World);
    schema.declare("b_in", ValueType::Bool, Scope::World);
    mustLoad(kFile);
  }
  void flags(bool a, bool b, double t = 0) {
    set("a_in", Value(a));
    set("b_in", Value(b));
    trace.clear();
    compose(t);
  }
};

}  // namespace

TEST_CASE("with no tuner active every parameter has its default", "[params][compose]") {
  Rig rig;
  rig.flags(false, false);
  CHECK(rig.number("walk.max_speed") == 0.25);
  CHECK(rig.number("defender.line_x") == -2.0);
  CHECK(rig.values.value(rig.table.find("kick.style")) == Value(std::string("safe")));
  CHECK(rig.trace.params.empty());  // nothing changed from the defaults
}

TEST_CASE("override: the higher priority wins whatever the definition order", "[params][compose]") {
  Rig rig;
  rig.flags(true, false);
  CHECK(rig.number("defender.line_x") == 0.5);
  rig.flags(true, true);
  CHECK(rig.number("defender.line_x") == 1.5);
  REQUIRE(rig.trace.param("defender.line_x"));
  CHECK(rig.trace.param("defender.line_x")->source == "HighB");
}

TEST_CASE("max and min merge with the value composed below them", "[params][compose]") {
  Rig rig;
  rig.flags(true, false);
  CHECK(rig.number("walk.max_speed") == 0.3);  // max(0.25, 0.3)
  rig.flags(true, true);
  CHECK(rig.number("walk.max_speed") == 0.2);  // min(max(0.25, 0.3), 0.2): HighB applies last
  rig.flags(false, true);
  CHECK(rig.number("walk.max_speed") == 0.2);  // min(0.25, 0.2)
}

TEST_CASE("sum adds to the lower layers, blend moves toward the setpoint by its weight",
          "[params][compose]") {
  Rig rig;
  std::map<std::string, Value> role{{"striker.shoot_distance", Value(3.0)}};
  REQUIRE(rig.composer->setRoleLayer(role, rig.diag));
  rig.flags(true, false);
  CHECK(rig.number("striker.shoot_distance") == 4.5);  // role 3.0 + 1.5
  CHECK(rig.number("team.press_count") == 2);          // 1 + 0.4 * (4 - 1) = 2.2, rounded: an int
  REQUIRE(rig.trace.param("striker.shoot_distance"));
  CHECK(rig.trace.param("striker.shoot_distance")->source == "Finishing");
}

TEST_CASE("a computed value outside the range is clamped and traced as clamped",
          "[params][compose]") {
  Rig rig;
  std::map<std::string, Value> role{{"striker.shoot_distance", Value(5.5)}};
  REQUIRE(rig.composer->setRoleLayer(role, rig.diag));
  rig.flags(true, false);
  CHECK(rig.number("striker.shoot_distance") == 6.0);  // 5.5 + 1.5 clamped to max
  REQUIRE(rig.trace.param("striker.shoot_distance"));
  CHECK(rig.trace.param("striker.shoot_distance")->source == "Finishing (clamped)");
}

TEST_CASE("non-numeric parameters take overrides", "[params][compose]") {
  Rig rig;
  rig.flags(false, true);
  CHECK(rig.values.value(rig.table.find("kick.style")) == Value(std::string("power")));
  rig.flags(false, false);
  CHECK(rig.values.value(rig.table.find("kick.style")) == Value(std::string("safe")));
  REQUIRE(rig.trace.param("kick.style"));
  CHECK(rig.trace.param("kick.style")->source == "default");  // back to the default: traced
}

TEST_CASE("the trace has only the parameters whose value or winner changed", "[params][compose]") {
  Rig rig;
  rig.flags(true, false);
  CHECK(rig.trace.params.size() == 4);  // line_x, max_speed, shoot_distance, press_count
  rig.flags(true, false);
  CHECK(rig.trace.params.empty());
}

TEST_CASE("the role layer replaces defaults and is validated as a whole",
          "[params][compose][layers]") {
  Rig rig;
  std::map<std::string, Value> good{{"walk.max_speed", Value(0.4)},
                                    {"team.press_count", Value(3.0)}};
  REQUIRE(rig.composer->setRoleLayer(good, rig.diag));
  rig.flags(false, false);
  CHECK(rig.number("walk.max_speed") == 0.4);
  CHECK(rig.number("team.press_count") == 3);  // a whole double is an int
  REQUIRE(rig.trace.param("walk.max_speed"));
  CHECK(rig.trace.param("walk.max_speed")->source == "role");

  Diagnostics d;
  std::map<std::string, Value> bad{
      {"walk.max_sped", Value(0.3)}, {"defender.line_x", Value(9.0)}, {"kick.style", Value(1.0)}};
  CHECK_FALSE(rig.composer->setRoleLayer(bad, d, {"striker.yaml", 4, 3}));
  CHECK_THAT(
      d.str(),
      Catch::Contains(
          "striker.yaml:4:3: error: role sets unknown parameter 'walk.max_sped' (did you mean "
          "'walk.max_speed'?)"));
  CHECK_THAT(d.str(), Catch::Contains(
                          "role value 9 of 'defender.line_x' is outside its range [-4.5, 4.5] m"));
  CHECK_THAT(d.str(),
             Catch::Contains("role value 1 of 'kick.style' is a double; expected a string"));
  rig.flags(false, false);
  CHECK(rig.number("walk.max_speed") == 0.4);  // the failed layer changed nothing
}

TEST_CASE("role values as text are parsed as the parameter's type at their own location",
          "[params][layers]") {
  Rig rig;
  Diagnostics d;
  std::map<std::string, ParamText> role{{"walk.max_speed", {"fast", {"striker.yaml", 5, 20}}}};
  CHECK_FALSE(rig.composer->setRoleLayer(role, d));
  CHECK_THAT(d.str(),
             Catch::Contains(
                 "striker.yaml:5:20: error: 'fast' is not a double (parameter 'walk.max_speed')"));
  role = {{"walk.max_speed", {"0.45", {"striker.yaml", 5, 20}}}};
  REQUIRE(rig.composer->setRoleLayer(role, d));
  rig.flags(false, false);
  CHECK(rig.number("walk.max_speed") == 0.45);
}

TEST_CASE("an explicit override beats every tuner and is validated", "[params][compose][layers]") {
  Rig rig;
  REQUIRE(rig.composer->setOverride("defender.line_x", Value(-1.0), rig.diag));
  rig.flags(true, true);
  CHECK(rig.number("defender.line_x") == -1.0);
  CHECK(rig.trace.param("defender.line_x")->source == "override");
  Diagnostics d;
  CHECK_FALSE(rig.composer->setOverride("defender.line_x", Value(10.0), d));
  CHECK_THAT(d.str(),
             Catch::Contains("override value 10 of 'defender.line_x' is outside its range"));
  rig.composer->clearOverride("defender.line_x");
  rig.flags(true, true);
  CHECK(rig.number("defender.line_x") == 1.5);
}

TEST_CASE(
    "equal-priority overrides declared exclusive: the tuner defined first wins and the conflict is "
    "traced",
    "[params][compose]") {
  TacticsRig rig;
  rig.mustLoad(R"(params:
  x: {default: 0, min: -10, max: 10}
tuners:
  - name: First
    set: {x: 1}
  - name: Second
    exclusive_with: First
    set: {x: 2}
)");
  rig.compose(0);
  CHECK(rig.number("x") == 1);
  CHECK(rig.trace.param("x")->source == "First");
  REQUIRE(rig.trace.errors.size() == 1);
  CHECK(rig.trace.errors[0] ==
        "tuners 'First' and 'Second' are both active and override 'x' at priority 0; 'First' "
        "(defined first) wins");
}

TEST_CASE("a computed setpoint is evaluated each tick while its tuner is active",
          "[params][compose]") {
  TacticsRig rig;
  rig.schema.declare("on", ValueType::Bool, Scope::World);
  int evaluations = 0;
  rig.scripts.define("ball_x * 0.5", {"ball_x"}, [&](const std::vector<double>& v) {
    ++evaluations;
    return v[0] * 0.5;
  });
  rig.mustLoad(R"(params:
  defender.line_x: {default: -2.0, min: -4.5, max: 4.5}
tuners:
  - name: Follow
    when: on
    set: {defender.line_x: "ball_x * 0.5"}
)");
  rig.set("on", Value(false));
  rig.set("ball_x", Value(2.0));
  rig.compose(0);
  CHECK(evaluations == 0);
  CHECK(rig.number("defender.line_x") == -2.0);
  rig.set("on", Value(true));
  rig.compose(1);
  CHECK(rig.number("defender.line_x") == 1.0);
  rig.set("ball_x", Value(20.0));
  rig.compose(2);
  CHECK(rig.number("defender.line_x") == 4.5);  // clamped
  CHECK(rig.trace.params.back().source == "Follow (clamped)");
  CHECK(evaluations == 2);
}

TEST_CASE("explain lists each parameter's layers and the winner", "[params][explain]") {
  Rig rig;
  std::map<std::string, Value> role{{"walk.max_speed", Value(0.28)}};
  REQUIRE(rig.composer->setRoleLayer(role, rig.diag));
  rig.flags(true, true);
  TickContext ctx;
  ctx.blackboard = rig.bb.get();
  ctx.params = &rig.values;
  auto all = rig.composer->explain(ctx);
  REQUIRE(all.size() == rig.table.size());
  const ParamExplanation& speed = all[rig.table.find("walk.max_speed")];
  CHECK(speed.defaultValue == Value(0.25));
  CHECK(speed.role == Value(0.28));
  REQUIRE(speed.tuners.size() == 2);
  CHECK(speed.tuners[0].tuner == "LowA");  // merge order: priority 1 before 9
  CHECK(speed.tuners[0].result == Value(0.3));
  CHECK(speed.tuners[1].tuner == "HighB");
  CHECK(speed.tuners[1].mode == MergeMode::Min);
  CHECK(speed.final == Value(0.2));
  CHECK(speed.winner == "HighB");
  CHECK(all[rig.table.find("striker.shoot_distance")].winner == "Finishing");
}

TEST_CASE("compose allocates nothing in steady state", "[params][compose][alloc]") {
  Rig rig;
  rig.flags(true, true, 0);  // first tick: string slots reach their capacity
  rig.flags(false, false, 1);
  TickContext ctx;
  ctx.blackboard = rig.bb.get();
  ctx.params = &rig.values;
  ctx.trace = nullptr;
  const test::HeapCount heap;
  for (int i = 0; i < 100; ++i) {
    rig.bb->set(rig.schema.find("a_in"), i % 2 == 0);
    rig.bb->set(rig.schema.find("b_in"), i % 3 == 0);
    ctx.time = 2 + i;
    rig.composer->compose(ctx, rig.values);
  }
  CHECK(heap.allocations() == 0);
  // The counter does count: a string too long for the small-string buffer allocates.
  const test::HeapCount bigString;
  std::string big(100, 'x');
  CHECK(bigString.allocations() >= 1);
  CHECK(big.size() == 100);
}

TEST_CASE("attached to an agent, composition runs before the root is ticked", "[params][agent]") {
  TacticsRig rig;
  rig.mustLoad(R"(params:
  defender.line_x: {default: -2.0, min: -4.5, max: 4.5}
director:
  flags:
    isDesperate: {when: penalized}
tuners:
  - name: LineDefense
    when: isDesperate
    set: {defender.line_x: 1.5}
)");
  Agent agent(rig.schema, rig.table, 1);
  rig.composer->attach(agent);
  WorldModel w;
  agent.tick(0, &w);
  CHECK(agent.parameters().get<double>(rig.table.find("defender.line_x")) == -2.0);
  w.penalized = true;
  agent.tick(0.1, &w);
  CHECK(*agent.blackboard().get<bool>(rig.schema.find("isDesperate")));
  CHECK(agent.parameters().get<double>(rig.table.find("defender.line_x")) == 1.5);
}
