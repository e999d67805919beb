#pragma once
// The compiled form of an <Arbitrator>: its policy and options, shared by every robot that runs
// the program. The runtime state (the intention) lives in the Arbitrator behaviour it creates.
#include "load/spec.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace libero {

// How an arbitrator picks its intention among the applicable options (docs/arbitrators.md).
enum class Policy : std::uint8_t { Priority, FinishPlan, Random, Sequence, Utility };
std::string_view toString(Policy p);
const std::vector<std::string>& policyNames();

// How one invocation or commitment condition of an option is decided.
enum class ConditionKind : std::uint8_t {
  Constant,     // invoke="true" / "false": no script is run
  Entry,        // invoke="{key}": a bool blackboard entry, false while never written
  Script,       // a Lua expression
  Node,         // an <Invoke>/<Commit> child behaviour: true iff its tick returns SUCCESS
  BodyGeneric,  // omitted, and the body is an arbitrator: the body's own invocation/commitment
  BodyRunning,  // commit omitted: true iff the body's last tick returned RUNNING
};

struct ConditionSpec {
  ConditionKind kind = ConditionKind::Constant;
  bool constant = false;
  SlotId slot = kNoSlot;
  const Expression* script = nullptr;  // set by the builder when the program is complete
  int node = -1;                       // index into ArbitratorSpec::children
};

// A utility: a number, a double blackboard entry (`{key}`) or a Lua value expression.
struct UtilitySpec {
  enum class Kind : std::uint8_t { None, Constant, Entry, Script } kind = Kind::None;
  double constant = 0;
  SlotId slot = kNoSlot;
  const Expression* script = nullptr;
};

struct ArbitratorOptionSpec {
  std::string name;
  SourceLocation where;
  ConditionSpec invoke;
  ConditionSpec commit;
  UtilitySpec utility;
  double weight = 1;
  bool interruptible = false;
  bool skippable = false;
  int body = -1;    // index into ArbitratorSpec::children
  int update = -1;  // index of the <Update> behaviour, or -1
  bool bodyIsArbitrator = false;
};

struct ArbitratorSpec : NodeSpec {
  Policy policy = Policy::Priority;
  double margin = 0;  // utility policy only
  // Reserved before any option is compiled: the builder keeps pointers to the script slots.
  std::vector<ArbitratorOptionSpec> options;
  std::unique_ptr<Behavior> create(const Instantiator& in) const override;
  void tickMemory(const MemoryRange& range) const override;
};

}  // namespace libero
