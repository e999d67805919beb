#pragma once
// What an expectation checks at one tick. A probe is resolved once against the built program
// (every name it uses must exist there: a load error otherwise), bound to each run's instance,
// then asked every tick of its window.
#include <libero/agent.hpp>
#include <libero/scenario.hpp>

#include "testing/physics_setup.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace libero::testing {

struct ScenarioData;

// What the runner saw at the end of one tick.
struct Observation {
  int tick = 0;
  double time = 0;
  Status status = Status::Idle;
  std::uint64_t cycle = 0;  // the tick's cycle number (TickContext::cycle)
  Agent* agent = nullptr;
  const WorldModel* world = nullptr;
  const std::vector<const Behavior*>* active = nullptr;  // running nodes, pre-order
  const std::map<std::string, std::vector<MockCall>>* calls = nullptr;
  int scored = 0, conceded = 0;  // goals since the start
};

class Probe {
 public:
  virtual ~Probe() = default;
  // Checks the names against the program and a throwaway instance of it.
  virtual void resolve(const ScenarioData& data, const Behavior& instance, Diagnostics& diag) {
    (void)data, (void)instance, (void)diag;
  }
  // Finds its nodes in a run's fresh instance.
  virtual void bind(const Behavior& root) { (void)root; }
  virtual bool holds(const Observation& o) const = 0;
  virtual std::string expected() const = 0;
  virtual std::string actual(const Observation& o) const = 0;
};

// Parses the one condition of an expectation map (`active: X`, `kick: {...}`, ...), skipping the
// keys listed in `ignore` (the temporal ones). Null with a diagnostic on error.
std::unique_ptr<Probe> parseProbe(const YAML::Node& map, const std::string& file,
                                  const std::vector<std::string>& ignore, Diagnostics& diag);
// The condition keys parseProbe knows, for did-you-mean.
const std::vector<std::string>& probeKeys();

}  // namespace libero::testing
