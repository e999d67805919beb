#pragma once
// Tactic scenarios (docs/scenarios.md): a behaviour, state machine, arbitrator or role run in
// isolation from an initial situation, with scripted world changes or sim2d physics, mocked
// skills and expectations over time. `libero test` runs scenario files; Catch2 tests use the
// same API:
//
//   libero::Diagnostics diag;
//   auto s = libero::testing::Scenario::load("tests/tactics/kick.yaml", diag);
//   REQUIRE(s);
//   auto result = s->run();
//   CHECK(result.passed());
#include <libero/error.hpp>
#include <libero/registry.hpp>
#include <libero/status.hpp>

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace libero {
struct WorldModel;
struct MotionCommand;
}  // namespace libero

namespace libero::testing {

struct ScenarioData;

// One expectation that did not hold: where it is written, at which tick it failed, what was
// expected and what was seen, with the active path and the trace events just before.
struct Failure {
  SourceLocation where;
  std::string expectation;  // "eventually within 3 s: kick toward the opponent goal ±10°"
  int tick = 0;
  double time = 0;
  std::string expected, actual;
  std::string activePath;           // describeActive() at the failing tick, "-" when idle
  std::vector<std::string> recent;  // the last trace events (oldest first)
  std::string str() const;          // the multi-line text `libero test` prints
};

// What ran: every node, state machine state and arbitrator option of the tested files
// (keyed "file:line:col kind name"), and which of them some tick reached.
struct Coverage {
  std::set<std::string> items;
  std::set<std::string> reached;
  void merge(const Coverage& other);
  std::vector<std::string> unreached() const;
};

// A skill call recorded by a mock: the tick, and every input port's value as text.
struct MockCall {
  int tick = 0;
  double time = 0;
  std::string path;
  std::map<std::string, std::string> inputs;
};

struct ScenarioResult {
  std::string name;  // the scenario's `scenario:` text
  std::string file;
  Diagnostics errors;  // load errors (then nothing ran)
  std::vector<Failure> failures;
  int ticks = 0;
  double simulated = 0;  // seconds of scenario time that ran
  double wallSeconds = 0;
  Status finalStatus = Status::Idle;
  std::map<std::string, std::vector<MockCall>> calls;  // by mock name (skill name or path pattern)
  Coverage coverage;
  bool passed() const { return errors.empty() && failures.empty(); }
  std::string str() const;  // "PASS name" or the failure report
};

// The world a scenario runs in when `physics:` names one. The engine has none built in; sim2d
// registers "sim2d" (registerSim2dPhysics() in the libero_scenario_sim2d library).
struct PhysicsSetup;
class Physics {
 public:
  virtual ~Physics() = default;
  virtual double period() const = 0;
  // What the tested robot perceives now (the scenario's score offset and overrides follow).
  virtual void sense(WorldModel& out) = 0;
  // The tested robot's command for the next step, then one step of the world.
  virtual void act(const MotionCommand& command) = 0;
};
using PhysicsFactory = std::function<std::unique_ptr<Physics>(const PhysicsSetup& setup)>;
void registerPhysics(const std::string& name, PhysicsFactory factory);
std::vector<std::string> physicsNames();
// Registers "sim2d"; defined in the libero_scenario_sim2d library (link it to use it).
void registerSim2dPhysics();

struct ScenarioOptions {
  // Node kinds the scenario's behaviour is built with (built-ins and plugins). Null: the
  // built-in nodes only. Mocks wrap a copy; this registry is not changed.
  const Registry* registry = nullptr;
};

class Scenario {
 public:
  // Reads the scenario, builds what it runs (with its mocks) and checks every expectation and
  // mock against it. Null with diagnostics (file:line:col) on any problem; nothing has run.
  static std::unique_ptr<Scenario> load(const std::string& path, Diagnostics& diag,
                                        const ScenarioOptions& options = {});
  // The same from text; relative paths resolve against `path`'s folder.
  static std::unique_ptr<Scenario> parse(const std::string& text, const std::string& path,
                                         Diagnostics& diag, const ScenarioOptions& options = {});
  ~Scenario();

  // Runs from the initial situation; every run starts fresh and gives the same result.
  ScenarioResult run();
  const std::string& name() const;
  const std::string& file() const;

 private:
  explicit Scenario(std::unique_ptr<ScenarioData> data);
  std::unique_ptr<ScenarioData> data_;
};

// Loads and runs one file; a load error becomes a failed result with `errors`.
ScenarioResult runScenarioFile(const std::string& path, const ScenarioOptions& options = {});
// The scenario files under the paths: files as given, folders searched recursively for
// *.yaml / *.yml, sorted. Missing paths go to diag.
std::vector<std::string> findScenarioFiles(const std::vector<std::string>& paths,
                                           Diagnostics& diag);
// JUnit XML: one <testsuite> with a <testcase> per result; failures and load errors as <failure>.
void writeJUnit(const std::vector<ScenarioResult>& results, std::ostream& out);

}  // namespace libero::testing
