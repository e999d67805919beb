// The shipped roles/tactics.yaml on a robot whose world model makes the team desperate: the
// composed parameters over a sequence of ticks, with hold time and hysteresis. Runs with the
// script test double (always) and with Lua ([lua], when the engine has it).
#include <libero/agent.hpp>

#include "tactics_support.hpp"

using namespace libero;

namespace {

bool luaAvailable() {
  auto lua = makeLuaScriptCompiler();
  Diagnostics d;
  return lua->parse("true", ExpressionUse::Condition, Dialect::Lua, {}, d).has_value();
}

// The conditions of roles/tactics.yaml, for the script test double.
void defineShippedScripts(test::FakeScripts& s) {
  s.define("score_diff < 0 and time_left < 180", {"score_diff", "time_left"},
           [](auto& v) { return v[0] < 0 && v[1] < 180; });
  s.define("score_diff > 0 and time_left < 120", {"score_diff", "time_left"},
           [](auto& v) { return v[0] > 0 && v[1] < 120; });
  s.define("ball_x > 0.5 and opponents_seen <= 1", {"ball_x", "opponents_seen"},
           [](auto& v) { return v[0] > 0.5 && v[1] <= 1; });
  s.define("ball_x < 0", {"ball_x"}, [](auto& v) { return v[0] < 0; });
}

struct Step {
  double t;
  int own, opp;
  double timeLeft, ballX;
  int opponentsSeen;
  bool desperate, counter;
  double lineX, shootDistance, maxSpeed;
  const char* why;
};

void runDesperateScenario(ScriptCompiler* scripts) {
  BlackboardSchema schema;
  ParamTable table;
  Diagnostics diag;
  declareWorldKeys(schema);
  TacticsOptions options;
  options.scripts = scripts;
  auto tactics =
      Tactics::load(LIBERO_SOURCE_DIR "/roles/tactics.yaml", schema, table, diag, options);
  INFO(diag.str());
  REQUIRE(tactics);
  Agent agent(schema, table, 7);
  ParameterComposer composer(table, tactics.get());
  composer.attach(agent);
  const ParamId line = table.find("defender.line_x"), shoot = table.find("striker.shoot_distance"),
                speed = table.find("walk.max_speed");
  const SlotId desperate = schema.find("isDesperate"),
               counter = schema.find("isCounterOpportunity");
  const std::vector<Step> steps = {
      {0.0, 0, 0, 600, -1.0, 3, false, false, -2.0, 2.5, 0.35, "level, early: defaults"},
      {0.5, 0, 1, 400, -1.0, 3, false, false, -2.0, 2.5, 0.35, "behind but early"},
      {1.0, 0, 1, 170, -1.0, 3, true, false, 1.5, 4.0, 0.5,
       "behind late: LineDefense, Finishing, Pressing"},
      {1.5, 1, 1, 169, -1.0, 3, true, false, 1.5, 4.0, 0.5, "equaliser: held (set 0.5 s ago)"},
      {2.5, 1, 1, 168, -1.0, 3, true, false, 1.5, 4.0, 0.5, "still held"},
      {3.0, 1, 1, 167, -1.0, 3, false, false, -2.0, 2.5, 0.35, "2 s after it was set: cleared"},
      {3.5, 1, 2, 166, -1.0, 3, false, false, -2.0, 2.5, 0.35,
       "behind again 0.5 s later: held clear"},
      {5.0, 1, 2, 165, -1.0, 3, true, false, 1.5, 4.0, 0.5, "hold over: desperate again"},
      {5.5, 1, 2, 164, 0.8, 1, true, true, 1.5, 4.0, 0.5,
       "counter too: LineDefense (10) beats its max"},
      {6.0, 2, 2, 163, 0.8, 1, true, true, 1.5, 4.0, 0.5, "equaliser, held"},
      {7.0, 2, 2, 162, 0.3, 2, false, true, 0.0, 3.0, 0.45,
       "not desperate; counter holds by hysteresis"},
      {7.5, 2, 2, 161, -0.2, 2, false, false, -2.0, 2.5, 0.35,
       "ball back in our half: counter off"},
  };
  for (const Step& s : steps) {
    WorldModel w;
    w.time = s.t;
    w.scoreOwn = s.own;
    w.scoreOpponent = s.opp;
    w.timeLeft = s.timeLeft;
    w.ballField = {s.ballX, 0};
    w.opponents.resize(static_cast<std::size_t>(s.opponentsSeen));
    agent.tick(s.t, &w);
    INFO("t=" << s.t << ": " << s.why);
    CHECK(*agent.blackboard().get<bool>(desperate) == s.desperate);
    CHECK(*agent.blackboard().get<bool>(counter) == s.counter);
    CHECK(agent.parameters().get<double>(line) == Approx(s.lineX));
    CHECK(agent.parameters().get<double>(shoot) == Approx(s.shootDistance));
    CHECK(agent.parameters().get<double>(speed) == Approx(s.maxSpeed));
  }
}

}  // namespace

TEST_CASE("desperate: behind late, the shipped tuners set the line, the shot and the speed",
          "[params][scenario]") {
  test::FakeScripts scripts;
  defineShippedScripts(scripts);
  runDesperateScenario(&scripts);
}

TEST_CASE("desperate scenario with the Lua conditions of roles/tactics.yaml",
          "[params][scenario][lua]") {
  if (!luaAvailable()) {
    WARN("Lua scripts are not available in this build: skipped");
    return;
  }
  runDesperateScenario(nullptr);
}

TEST_CASE("protecting a lead: min keeps the line back, blend halves toward a slow walk",
          "[params][scenario]") {
  test::TacticsRig rig;
  defineShippedScripts(rig.scripts);
  rig.tactics = Tactics::load(LIBERO_SOURCE_DIR "/roles/tactics.yaml", rig.schema, rig.table,
                              rig.diag, TacticsOptions{&rig.scripts});
  REQUIRE(rig.tactics);
  rig.bb = std::make_unique<Blackboard>(rig.schema);
  rig.values = Parameters(rig.table);
  ParameterComposer composer(rig.table, rig.tactics.get());
  std::map<std::string, Value> role{{"defender.line_x", Value(-1.0)}};
  REQUIRE(composer.setRoleLayer(role, rig.diag));
  rig.bb->sync();
  rig.set("score_diff", Value(std::int64_t{1}));
  rig.set("time_left", Value(100.0));
  rig.set("ball_x", Value(-1.0));
  rig.set("opponents_seen", Value(std::int64_t{3}));
  TickContext ctx;
  ctx.blackboard = rig.bb.get();
  ctx.params = &rig.values;
  composer.compose(ctx, rig.values);
  CHECK(rig.number("defender.line_x") == -3.5);          // min(-1.0 from the role, -3.5)
  CHECK(rig.number("walk.max_speed") == Approx(0.275));  // 0.35 + 0.5 * (0.2 - 0.35)
}

TEST_CASE("Lua: a computed setpoint follows the ball, and a flag's syntax error names its place",
          "[params][lua]") {
  if (!luaAvailable()) {
    WARN("Lua scripts are not available in this build: skipped");
    return;
  }
  BlackboardSchema schema;
  ParamTable table;
  Diagnostics diag;
  declareWorldKeys(schema);
  auto tactics = Tactics::parse(R"(params:
  defender.line_x: {default: -2.5, min: -4.5, max: 4.5}
tuners:
  - name: Follow
    set: {defender.line_x: "ball_x - 1.0"}
)",
                                "t.yaml", schema, table, diag);
  INFO(diag.str());
  REQUIRE(tactics);
  Blackboard bb(schema);
  Parameters values(table);
  ParameterComposer composer(table, tactics.get());
  TickContext ctx;
  ctx.blackboard = &bb;
  ctx.params = &values;
  bb.set(schema.find("ball_x"), 2.0);
  composer.compose(ctx, values);
  CHECK(values.get<double>(table.find("defender.line_x")) == 1.0);
  bb.set(schema.find("ball_x"), 9.0);
  composer.compose(ctx, values);
  CHECK(values.get<double>(table.find("defender.line_x")) == 4.5);  // clamped

  Diagnostics bad;
  CHECK_FALSE(Tactics::parse("director:\n  flags:\n    f: {when: \"score_diff <\"}\n", "bad.yaml",
                             schema, table, bad));
  CHECK_THAT(bad.str(), Catch::Contains("bad.yaml:3:15: error:"));
}
