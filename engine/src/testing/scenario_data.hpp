#pragma once
// The loaded form of a scenario file: what runs, the world, mocks and expectations, all
// resolved against the built program (so a run does no name lookups).
#include <libero/agent.hpp>
#include <libero/program.hpp>
#include <libero/roles.hpp>
#include <libero/scenario.hpp>
#include <libero/tactics.hpp>

#include "script/script_compiler.hpp"
#include "testing/physics_setup.hpp"
#include "testing/probe.hpp"

#include <memory>
#include <string>
#include <vector>

namespace libero::testing {

// One mock: a skill replaced by name (`skill:`) or every skill whose node path matches a
// wildcard (`path:`). It returns `results` in order per activation (the last repeats), or
// what its Lua expression returns ("success", "failure", "running").
struct MockSpec {
  std::string label;    // the skill name or the path pattern, as written
  std::string skill;    // non-empty: by name
  std::string pattern;  // non-empty: by node path
  SourceLocation where;
  std::vector<Status> results;
  std::string lua;
  SourceLocation luaWhere;
  const Expression* script = nullptr;
  SlotId resultSlot = kNoSlot, stateTimeSlot = kNoSlot, ticksSlot = kNoSlot, callsSlot = kNoSlot;
  // Input ports the expression reads by name: the mock copies their values into these slots.
  std::vector<std::pair<std::string, SlotId>> portSlots;
  NodeCategory category = NodeCategory::Action;  // for skills no plugin provides
  // What the mock commands while it is ticked (so a mocked skill can move the robot on sim2d
  // and be checked by motion and kick expectations).
  enum class Motion : std::uint8_t {
    None,
    Stand,
    Velocity,
    WalkToBall,
    WalkTo,
    KickGoal,
    KickOwnGoal,
    KickAngle
  };
  Motion motion = Motion::None;
  Pose2 motionPose;  // Velocity: vx, vy, omega; WalkTo: target; KickAngle: theta
  double kickStrength = 0.8;
  int instances = 0;                     // nodes replaced (load-time check)
  std::vector<MockCall>* log = nullptr;  // set per run
};

struct ScriptStep {
  int tick = -1;     // either a tick ...
  double time = -1;  // ... or a time (seconds)
  SourceLocation where;
  WorldPatch world;
  struct Assignment {
    std::string key;
    std::string text;
    SourceLocation where;
    SlotId slot = kNoSlot;
    Value value;
  };
  std::vector<Assignment> blackboard;
};

// When an expectation is checked.
enum class When : std::uint8_t { At, AtEnd, Eventually, Always, Never };

struct Expectation {
  When when = When::AtEnd;
  double at = -1;  // At: seconds (or atTick)
  int atTick = -1;
  double from = 0;    // window start, seconds
  double until = -1;  // window end (within), seconds; -1: the end of the run
  SourceLocation where;
  std::unique_ptr<Probe> probe;
  std::string describe() const;  // "eventually within 3 s: kick toward the opponent goal ±10°"
  // The failure's expected line, in the words of the form: the condition where it had to hold
  // at the failing tick (at, at_end, always), "never COND" (the failing tick is where it held),
  // "COND at some tick from 1 s to 3 s" (eventually fails at the end of its window).
  std::string expectedText() const;
};

struct ScenarioData {
  std::string name, file;
  SourceLocation nameWhere;
  // What runs.
  std::vector<std::string> behaviorFiles;
  std::string main;
  SourceLocation mainWhere;  // where `main` was written (the scenario's or its role's)
  std::string rolePath, tacticsPath;
  RoleDef role;
  bool hasRole = false;
  bool runKnown = false;  // the run section named what runs, and it exists
  std::map<std::string, ParamText> params;
  std::map<std::string, std::pair<bool, SourceLocation>> flags;
  std::uint64_t seed = 1;
  double rate = 30;
  int ticks = 0;  // the run's length
  // World.
  PhysicsSetup setup;
  std::string physics;  // empty: scripted
  SourceLocation physicsWhere;
  std::vector<ScriptStep> script;
  std::vector<std::shared_ptr<MockSpec>> mocks;
  std::vector<Expectation> expectations;

  // Built.
  Registry registry;
  BlackboardSchema schema;
  ParamTable paramTable;
  std::unique_ptr<ScriptCompiler> scripts;
  std::unique_ptr<Tactics> tactics;
  std::shared_ptr<const Program> program;
  Coverage coverageItems;  // every node, state and option of the program
};

// scenario_reader.cpp: YAML -> ScenarioData (syntax, keys, values). Returns false when an error
// leaves the data unfit to build; unknown top-level keys are reported but do not, so the caller
// builds and then fails the load on any diagnostic.
bool readScenario(const std::string& text, const std::string& path, ScenarioData& out,
                  Diagnostics& diag);
// scenario_build.cpp: builds the program with the mocks and resolves every name.
bool buildScenario(ScenarioData& data, const Registry* base, Diagnostics& diag);
// scenario_run.cpp: one run from the initial situation.
ScenarioResult runScenario(ScenarioData& data);
// scenario.cpp: the registered physics named `name` (checked at load).
std::unique_ptr<Physics> makePhysics(const std::string& name, const PhysicsSetup& setup);
// The role layer, overrides and forced flags of the scenario, applied to a composer.
bool configureScenarioComposer(const ScenarioData& data, ParameterComposer& composer,
                               Diagnostics& diag);

}  // namespace libero::testing
