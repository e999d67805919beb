// Reloading the files around the trees: a team's tactics file (director and tuners) and Lua
// skill files. Same rule as for trees: the whole change goes live at a tick boundary or none
// of it does, and every error names file:line:col.
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include "reload_files.hpp"
#include "script/lua_skill.hpp"
#include "support/fixtures.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace libero;
using namespace libero::test;

namespace {

const char* kTree = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/></Sequence></BehaviorTree></root>)";

// test.speed is declared here (its declaration cannot change while the team runs: its id and
// default are in use) and set by an always-active tuner, whose setpoint the edits change.
std::string tactics(double setpoint, const std::string& setKey = "set") {
  return "params:\n  test.speed: {default: 0.25, min: 0.0, max: 1.0, unit: m/s}\n"
         "tuners:\n  - name: Fast\n    " +
         setKey + ": {test.speed: " + std::to_string(setpoint) + "}\n";
}

// A one-robot team whose tactics file declares test.speed.
struct TacticsTeam {
  Fixture f;
  ReloadFiles files;
  std::unique_ptr<TeamRuntime> team;
  TacticsTeam() {
    TeamDef def;
    def.name = "T";
    def.tactics = files.write("tactics.yaml", tactics(0.4));
    RoleDef r;
    r.name = "striker";
    r.behavior = files.write("tree.xml", kTree);
    def.roles["striker"] = r;
    def.robots.push_back({1, "striker", {}});
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
  }
  double speed(double t) {
    Agent& a = *team->robots()[0].agent;
    a.tick(t, nullptr);
    return std::get<double>(a.parameters().value(team->params().find("test.speed")));
  }
};

// A one-robot team whose role comes from a role file, with `params:` the edits change.
struct RoleFileTeam {
  Fixture f;
  ReloadFiles files;
  std::string rolePath;
  std::unique_ptr<TeamRuntime> team;
  static std::string role(const std::string& params) {
    return "role: Striker\nbehavior: tree.xml\nparams:\n" + params;
  }
  RoleFileTeam() {
    files.write("tree.xml", kTree);
    TeamDef def;
    def.name = "T";
    def.tactics = files.write(
        "tactics.yaml", "params:\n  test.speed: {default: 0.25, min: 0.0, max: 1.0, unit: m/s}\n");
    rolePath = files.write("role.yaml", role("  test.speed: 0.3\n"));
    Diagnostics diag;
    RoleDef r;
    REQUIRE(loadRole(rolePath, r, diag));
    def.roles["striker"] = r;
    def.robots.push_back({1, "striker", {}});
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    REQUIRE(team->build(diag));
  }
  double speed(double t) {
    Agent& a = *team->robots()[0].agent;
    a.tick(t, nullptr);
    return std::get<double>(a.parameters().value(team->params().find("test.speed")));
  }
};

// A Lua skill that points the head at a pitch the file sets, counting its starts in yaw.
std::string luaSkill(int pitch, const std::string& extra = "") {
  return "return {\n  name = \"LuaHead\",\n  description = \"test\",\n  category = \"action\",\n" +
         extra +
         "  start = function(self) self.starts = (self.starts or 0) + 1 end,\n"
         "  tick = function(self)\n    motion.head(self.starts, " +
         std::to_string(pitch) + ")\n    return \"running\"\n  end,\n}\n";
}

struct LuaTeam {
  Fixture f;
  ReloadFiles files;
  std::string skill = files.write("head.lua", luaSkill(1));
  std::unique_ptr<TeamRuntime> team;
  LuaTeam() {
    Diagnostics diag;
    REQUIRE(loadLuaSkill(skill, f.registry, diag));
    TeamDef def;
    def.name = "T";
    RoleDef r;
    r.name = "striker";
    r.behavior = files.write("tree.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><LuaHead name="H"/></Sequence></BehaviorTree></root>)");
    def.roles["striker"] = r;
    def.robots.push_back({1, "striker", {}});
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    REQUIRE(team->build(diag));
    f.script("A", {Status::Success});
  }
  const MotionCommand& tick(double t) {
    Agent& a = *team->robots()[0].agent;
    a.tick(t, nullptr);
    return a.command();
  }
};

}  // namespace

TEST_CASE("reloader: an edited tactics file goes live with new composers", "[reload][tactics]") {
  TacticsTeam t;
  CHECK(t.speed(0) == Approx(0.4));
  Reloader reloader({t.team.get()});
  const Tactics* before = t.team->tactics();
  t.files.write("tactics.yaml", tactics(0.6));
  std::ostringstream log;
  REQUIRE(reloader.check(log));
  INFO(log.str());
  CHECK(log.str().find("reloaded tactics of T") != std::string::npos);
  CHECK(t.team->tactics() != before);
  CHECK(t.speed(0.1) == Approx(0.6));
}

TEST_CASE("reloader: an invalid tactics file keeps the running tactics and reports file:line:col",
          "[reload][tactics]") {
  TacticsTeam t;
  Reloader reloader({t.team.get()});
  const Tactics* before = t.team->tactics();
  const std::string path = t.files.write("tactics.yaml", tactics(0.6, "sett"));
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  INFO(log.str());
  CHECK(t.team->tactics() == before);
  CHECK(t.speed(0.1) == Approx(0.4));
  CHECK(log.str().find("kept the running program of tactics of T") != std::string::npos);
  CHECK(log.str().find(path + ":5:5:") != std::string::npos);
  CHECK(log.str().find("'set'") != std::string::npos);  // did you mean
  CHECK(reloader.stats().rejected == 1);
}

TEST_CASE("reloader: a tactics edit that changes a declared parameter is rejected with its place",
          "[reload][tactics]") {
  TacticsTeam t;
  Reloader reloader({t.team.get()});
  const std::string path = t.files.write(
      "tactics.yaml", "params:\n  test.speed: {default: 0.5, min: 0.0, max: 1.0, unit: m/s}\n");
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  INFO(log.str());
  CHECK(log.str().find(path + ":2:3:") != std::string::npos);
  CHECK(log.str().find("already declared") != std::string::npos);
  CHECK(t.speed(0.1) == Approx(0.4));
}

TEST_CASE("reloader: a role file's edited params go live for the robots playing it",
          "[reload][roles]") {
  RoleFileTeam t;
  CHECK(t.speed(0) == Approx(0.3));
  Reloader reloader({t.team.get()});
  t.files.write("role.yaml", RoleFileTeam::role("  test.speed: 0.7\n"));
  std::ostringstream log;
  REQUIRE(reloader.check(log));
  INFO(log.str());
  CHECK(t.speed(0.1) == Approx(0.7));
  // A setting the file no longer has is gone: the parameter's default again.
  t.files.write("role.yaml", "role: Striker\nbehavior: tree.xml\n");
  REQUIRE(reloader.check(log));
  CHECK(t.speed(0.2) == Approx(0.25));
}

TEST_CASE("reloader: a role file with invalid params keeps the running role and reports each error",
          "[reload][roles]") {
  RoleFileTeam t;
  Reloader reloader({t.team.get()});
  const auto program = t.team->program("striker");
  t.files.write("role.yaml", RoleFileTeam::role("  test.speed: 5.0\n  test.sped: 0.2\n"));
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  INFO(log.str());
  CHECK(log.str().find("kept the running program of striker") != std::string::npos);
  CHECK(log.str().find(t.rolePath + ":4:15: error: role value 5") != std::string::npos);
  CHECK(log.str().find(t.rolePath + ":5:14: error: role sets unknown parameter 'test.sped'") !=
        std::string::npos);
  CHECK(log.str().find("did you mean 'test.speed'") != std::string::npos);
  CHECK(t.team->program("striker") == program);
  CHECK(t.speed(0.1) == Approx(0.3));
  // Fixed, it goes live.
  t.files.write("role.yaml", RoleFileTeam::role("  test.speed: 0.9\n"));
  REQUIRE(reloader.check(log));
  CHECK(t.speed(0.2) == Approx(0.9));
}

TEST_CASE("reloader: an edited Lua skill restarts its running instances with the new code",
          "[reload][lua]") {
  LuaTeam t;
  CHECK(t.tick(0).headPitch == 1);
  CHECK(t.tick(0.1).headYaw == 1);  // started once
  Reloader reloader({t.team.get()});
  Diagnostics diag;
  REQUIRE(reloader.watchLuaSkill(t.skill, diag));
  auto before = t.team->program("striker");
  t.files.write("head.lua", luaSkill(2));
  std::ostringstream log;
  REQUIRE(reloader.check(log));
  INFO(log.str());
  CHECK(log.str().find("skill LuaHead") != std::string::npos);
  CHECK(t.team->program("striker") != before);
  const MotionCommand& c = t.tick(0.2);
  CHECK(c.headPitch == 2);  // the new code
  CHECK(c.headYaw == 1);    // a fresh instance: its first start
  // The old registry entry is untouched: a later reload of the tree alone still gets the new skill.
  t.files.write("tree.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><LuaHead name="H2"/></Sequence></BehaviorTree></root>)");
  REQUIRE(reloader.check(log));
  CHECK(t.tick(0.3).headPitch == 2);
}

TEST_CASE("reloader: a Lua skill file with an error keeps the old skill and reports file:line",
          "[reload][lua]") {
  LuaTeam t;
  t.tick(0);
  Reloader reloader({t.team.get()});
  Diagnostics diag;
  REQUIRE(reloader.watchLuaSkill(t.skill, diag));
  auto before = t.team->program("striker");
  t.files.write("head.lua", luaSkill(2, "  tick = function(self) return \n"));
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  INFO(log.str());
  CHECK(t.team->program("striker") == before);
  CHECK(log.str().find("head.lua:") != std::string::npos);
  CHECK(log.str().find("kept the running program of skill LuaHead, striker") != std::string::npos);
  const MotionCommand& c = t.tick(0.1);
  CHECK(c.headPitch == 1);  // the old code, still running its first start
  CHECK(c.headYaw == 1);
}
