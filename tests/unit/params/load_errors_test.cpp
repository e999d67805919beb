// Every load error of a tactics file names file:line:col (1-based) and what was expected.
#include <libero/roles.hpp>

#include "tactics_support.hpp"

#include <filesystem>
#include <fstream>

using namespace libero;
using libero::test::TacticsRig;

namespace {

const char* kParams = R"(params:
  walk.max_speed: {type: double, default: 0.25, min: 0.05, max: 0.5, unit: m/s}
  defender.line_x: {default: -2.0, min: -4.5, max: 4.5, unit: m}
)";

std::string loadError(const std::string& yaml) {
  TacticsRig rig;
  REQUIRE_FALSE(rig.load(yaml));
  return rig.errors();
}

}  // namespace

TEST_CASE("unknown parameter is an error with did-you-mean at the key", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    set: {walk.max_sped: 0.4}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:6:11: error: unknown parameter 'walk.max_sped'"));
  CHECK_THAT(e, Catch::Contains("did you mean 'walk.max_speed'?"));
}

TEST_CASE("a setpoint of the wrong type is an error at the value", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    set: {walk.max_speed: true}
)");
  CHECK_THAT(
      e, Catch::Contains(
             "tactics.yaml:6:27: error: 'walk.max_speed' is a double (m/s); 'true' is not one"));
}

TEST_CASE("a literal setpoint outside the declared range is an error", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    set: {walk.max_speed: {max: 0.9}}
)");
  CHECK_THAT(
      e, Catch::Contains(
             "tactics.yaml:6:33: error: tuner 'Pressing' sets 'walk.max_speed' to 0.9, outside its "
             "range [0.05, 0.5] m/s"));
}

TEST_CASE("a sum literal is a difference and is not range-checked", "[params][errors]") {
  TacticsRig rig;
  rig.mustLoad(std::string(kParams) + R"(tuners:
  - name: Deeper
    set: {defender.line_x: {sum: -6.0}}
)");
}

TEST_CASE("unknown flag in a tuner condition is an error with did-you-mean", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(director:
  flags:
    isDesperate: {when: desperate_input}
tuners:
  - name: Pressing
    when: isDesprate
    set: {walk.max_speed: 0.4}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:6:25: error: flag: unknown flag 'desperate_input'"));
  CHECK_THAT(e, Catch::Contains("tactics.yaml:9:11: error: tuner: unknown flag 'isDesprate' (did "
                                "you mean 'isDesperate'?)"));
}

TEST_CASE("unknown merge mode is an error with did-you-mean", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    set: {walk.max_speed: {maxi: 0.4}}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:6:28: error: unknown merge mode 'maxi'"));
  CHECK_THAT(e, Catch::Contains("did you mean 'max'?"));
}

TEST_CASE("a blend needs a weight in [0, 1]", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: A
    set: {walk.max_speed: {blend: 0.4}}
  - name: B
    set: {walk.max_speed: {blend: 0.4, weight: 1.5}}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:6:27: error: a blend setpoint needs weight:"));
  CHECK_THAT(e, Catch::Contains("tactics.yaml:8:48: error: weight: is a number in [0, 1]"));
}

TEST_CASE("duplicate tuner names are an error naming both places", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    set: {walk.max_speed: 0.4}
  - name: Pressing
    priority: 1
    set: {walk.max_speed: 0.3}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:7:11: error: duplicate tuner name 'Pressing' (first "
                                "defined at tactics.yaml:5:11)"));
}

TEST_CASE("malformed YAML is an error at the parser's position", "[params][errors]") {
  auto e = loadError("tuners:\n  - name: [Pressing\n");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:3:1: error: malformed YAML"));
}

TEST_CASE("equal-priority overrides of one parameter are a load error naming both tuners",
          "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(director:
  flags:
    a: {when: a_in}
    b: {when: b_in}
tuners:
  - name: LineDefense
    when: a
    priority: 10
    set: {defender.line_x: 1.5}
  - name: Retreat
    when: b
    priority: 10
    set: {defender.line_x: -3.0}
)");
  CHECK_THAT(
      e,
      Catch::Contains(
          "tactics.yaml:16:28: error: tuners 'LineDefense' (tactics.yaml:12:28) and 'Retreat' both "
          "override 'defender.line_x' at priority 10"));
  CHECK_THAT(e, Catch::Contains("declare exclusive_with: LineDefense in Retreat"));
}

TEST_CASE("exclusive_with allows equal-priority overrides; an unknown name is an error",
          "[params][errors]") {
  const std::string body = std::string(kParams) + R"(tuners:
  - name: LineDefense
    set: {defender.line_x: 1.5}
  - name: Retreat
    exclusive_with: )";
  TacticsRig ok;
  ok.scripts.define("unused", {}, [](auto&) { return 0.0; });
  ok.mustLoad(body + "LineDefense\n    set: {defender.line_x: -3.0}\n");
  auto e = loadError(body + "LineDefence\n    set: {defender.line_x: -3.0}\n");
  CHECK_THAT(
      e, Catch::Contains(
             "tactics.yaml:8:21: error: exclusive_with: unknown tuner 'LineDefence' (did you mean "
             "'LineDefense'?)"));
}

TEST_CASE("a parameter declared twice must be declared identically", "[params][errors]") {
  TacticsRig rig;
  ParamSpec skill;
  skill.name = "walk.max_speed";
  skill.defaultValue = 0.25;
  skill.min = 0.05;
  skill.max = 0.5;
  skill.unit = "m/s";
  rig.table.declare(skill);
  rig.mustLoad(kParams);  // identical: merged
  CHECK(rig.table.size() == 2);
  TacticsRig other;
  skill.max = 0.6;
  other.table.declare(skill);
  REQUIRE_FALSE(other.load(kParams));
  CHECK_THAT(
      other.errors(),
      Catch::Contains("tactics.yaml:2:3: error: parameter 'walk.max_speed' is already declared as "
                      "double default 0.25 in [0.05, 0.6] m/s; this declaration differs"));
}

TEST_CASE("a declared default outside the range is an error", "[params][errors]") {
  auto e = loadError("params:\n  x: {default: 7, min: 0, max: 1}\n");
  CHECK_THAT(
      e, Catch::Contains("tactics.yaml:2:16: error: default 7 of 'x' is outside its range [0, 1]"));
}

TEST_CASE("a flag reads only the flags above it", "[params][errors]") {
  auto e = loadError(R"(director:
  flags:
    first: {when: second}
    second: {when: true}
)");
  CHECK_THAT(e, Catch::Contains(
                    "tactics.yaml:3:19: error: flag 'second' is defined at or below this one"));
}

TEST_CASE("a bare condition on a non-bool key is an error with a hint", "[params][errors]") {
  auto e = loadError("director:\n  flags:\n    far: {when: ball_x}\n");
  CHECK_THAT(e,
             Catch::Contains("tactics.yaml:3:17: error: flag: 'ball_x' is a double, not a flag"));
  CHECK_THAT(e, Catch::Contains("ball_x > 0"));
}

TEST_CASE("unknown keys are errors with did-you-mean", "[params][errors]") {
  auto e = loadError(std::string(kParams) + R"(tuners:
  - name: Pressing
    priorty: 3
    set: {walk.max_speed: 0.4}
director:
  flags:
    f: {when: true, hold: 2.0, hodl: 1}
)");
  CHECK_THAT(e, Catch::Contains("tactics.yaml:6:5: error: unknown key 'priorty' in a tuner"));
  CHECK_THAT(e, Catch::Contains("did you mean 'priority'?"));
  CHECK_THAT(e, Catch::Contains("tactics.yaml:10:32: error: unknown key 'hodl' in a flag"));
}

TEST_CASE("a flag needs when: or both on: and off:", "[params][errors]") {
  auto e = loadError("director:\n  flags:\n    f: {on: true}\n");
  CHECK_THAT(e,
             Catch::Contains(
                 "tactics.yaml:3:5: error: flag 'f' needs when: or both on: and off: (add off:"));
}

TEST_CASE("min, max, sum and blend need a numeric parameter", "[params][errors]") {
  auto e = loadError(R"(params:
  kick.enabled: {type: bool, default: true}
tuners:
  - name: A
    set: {kick.enabled: {max: true}}
)");
  CHECK_THAT(
      e,
      Catch::Contains(
          "tactics.yaml:5:25: error: merge mode 'max' needs a number; 'kick.enabled' is a bool"));
}

TEST_CASE("a script the compiler rejects is a load error at the condition", "[params][errors]") {
  // The fake compiler knows no script: it reports like a Lua syntax error would.
  auto e = loadError("director:\n  flags:\n    late: {when: \"time_left < 60\"}\n");
  CHECK_THAT(
      e, Catch::Contains(
             "tactics.yaml:3:18: error: fake script compiler: unknown script 'time_left < 60'"));
}

TEST_CASE("a script reading an unknown key is an error with did-you-mean", "[params][errors]") {
  TacticsRig rig;
  rig.scripts.define("time_lef < 60", {"time_lef"}, [](auto& v) { return v[0] < 60; });
  REQUIRE_FALSE(rig.load("director:\n  flags:\n    late: {when: \"time_lef < 60\"}\n"));
  CHECK_THAT(
      rig.errors(),
      Catch::Contains("tactics.yaml:3:18: error: unknown flag or key 'time_lef' in 'time_lef < 60' "
                      "(did you mean 'time_left'?)"));
}

TEST_CASE("a tuner's Lua condition reading an unknown flag is an error with did-you-mean",
          "[params][errors]") {
  TacticsRig rig;
  rig.scripts.define("isDesprate and ball_x > 0", {"isDesprate", "ball_x"},
                     [](auto& v) { return v[0] != 0 && v[1] > 0; });
  REQUIRE_FALSE(rig.load(std::string(kParams) + R"(director:
  flags:
    isDesperate: {when: penalized}
tuners:
  - name: Pressing
    when: "isDesprate and ball_x > 0"
    set: {walk.max_speed: 0.4}
)"));
  CHECK_THAT(rig.errors(),
             Catch::Contains("tactics.yaml:9:11: error: unknown flag or key 'isDesprate' in "
                             "'isDesprate and ball_x > 0' (did you mean 'isDesperate'?)"));
}

// The role layer as a match applies it: a role file read by loadRole, its params: checked
// against the declared parameters at their own file:line:col, nothing applied on error.
TEST_CASE("a role file's unknown, ill-typed or out-of-range parameter is an error at its value",
          "[params][errors][layers]") {
  TacticsRig rig;
  rig.mustLoad(kParams);
  const auto dir = std::filesystem::temp_directory_path() / "libero_params_role_errors";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "defender.yaml").string();
  std::ofstream(dir / "defender.xml") << "<root/>\n";  // loadRole checks that it exists
  {
    std::ofstream out(path);
    out << "role: Defender\n"
           "behavior: defender.xml\n"
           "params:\n"
           "  walk.max_sped: 0.3\n"
           "  defender.line_x: 9\n"
           "  walk.max_speed: fast\n";
  }
  RoleDef role;
  Diagnostics d;
  REQUIRE(loadRole(path, role, d));
  std::map<std::string, ParamText> values;
  for (const auto& [name, s] : role.params) values[name] = {s.value, s.where};
  CHECK_FALSE(rig.composer->setRoleLayer(values, d));
  std::filesystem::remove_all(dir);
  const std::string e = d.str();
  CHECK_THAT(e, Catch::Contains(path + ":4:18: error: role sets unknown parameter "
                                       "'walk.max_sped' (did you mean 'walk.max_speed'?)"));
  CHECK_THAT(e, Catch::Contains(path + ":5:20: error: role value 9 of 'defender.line_x' is "
                                       "outside its range [-4.5, 4.5] m"));
  CHECK_THAT(e, Catch::Contains(path + ":6:19: error: 'fast' is not a double (parameter "
                                       "'walk.max_speed')"));
  rig.compose(0);
  CHECK(rig.number("defender.line_x") == -2.0);  // nothing of the failed layer applied
}
