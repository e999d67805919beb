#pragma once
// Shared helpers of the engine's unit tests: a registry with scripted test skills, building a
// program from XML text, and ticking it with a hand-made context.
#include <libero/behavior.hpp>
#include <libero/loader.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>

#include <deque>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace libero::test {

// What the scripted skills did, shared by every instance in one fixture.
struct Journal {
  std::vector<std::string> events;                   // "start:A", "run:A", "halt:A"
  std::map<std::string, std::deque<Status>> script;  // statuses a skill named by `name` returns
  std::string str() const {
    std::string s;
    for (const auto& e : events) s += (s.empty() ? "" : " ") + e;
    return s;
  }
  int count(const std::string& e) const {
    int n = 0;
    for (const auto& x : events) n += x == e;
    return n;
  }
};

// A program built from XML with the test skills registered, ready to tick.
class Fixture {
 public:
  Fixture();
  // Builds; on errors, `diag` holds them and the result is false.
  bool load(const std::string& xml, const std::string& main = {});
  Status tick();
  Behavior& root() { return *root_; }
  // Queue the statuses the skill instance named `name` returns on its next ticks
  // (after the queue runs out it repeats the last one; default SUCCESS).
  void script(const std::string& name, std::vector<Status> statuses);
  // Registers more scripted test skills under other IDs (stand-ins for skills that a plugin
  // provides later): a stateful action like Act, or a synchronous condition like Check.
  void addTestAction(const std::string& id);
  void addTestCondition(const std::string& id);

  Registry registry;
  BlackboardSchema schema;
  ParamTable params;
  Diagnostics diag;
  Journal journal;
  std::shared_ptr<const Program> program;
  std::unique_ptr<Blackboard> blackboard;
  Parameters values;
  MotionCommand motion;
  std::mt19937_64 rng{42};
  TickContext ctx;

 private:
  std::unique_ptr<Behavior> root_;
};

}  // namespace libero::test
