#pragma once
// The compiled form of one <StateMachine> reference (one CABSL option): states, transitions,
// arguments, constants, state variables and the slots of the built-in symbols. Immutable once
// built; every robot's Option instance reads it (docs/state-machines.md).
#include <libero/expression.hpp>

#include "fsm/builtin_condition.hpp"
#include "load/spec.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace libero {

enum class StateKind : std::uint8_t { Normal, Initial, Target, Aborted };
std::string_view toString(StateKind k);

// One `<Goto state="x" .../>`: its condition is exactly one of these forms.
struct GotoSpec {
  std::uint32_t target = 0;            // state index
  const Expression* script = nullptr;  // if="..." compiled by the script compiler
  BuiltinCondition builtin;            // if="..." in a form evaluated natively
  int conditionNode = -1;              // index among the option's children of a condition node
  std::string reason;                  // the condition's text, for traces
  SourceLocation where;
  bool always() const { return !script && !builtin.valid() && conditionNode < 0; }
};

struct StateSpec {
  std::string name;
  StateKind kind = StateKind::Normal;
  SourceLocation where;
  std::vector<GotoSpec> transitions;
  std::uint32_t actionBegin = 0, actionEnd = 0;  // the action's nodes among the option's children
};

// An argument is copied by value into `local` on every call: from `source` (the call site's
// key or literal) when that holds a value, else the default.
struct ArgumentSpec {
  std::string name;
  SlotId local = kNoSlot;
  SlotId source = kNoSlot;
  Value fallback;  // the default; monostate when the argument is required
  bool hasDefault = false;
};

// A constant is written into `local` when the option is activated: the literal, or the
// parameter's composed value of that tick.
struct ConstantSpec {
  std::string name;
  SlotId local = kNoSlot;
  ParamId param = kNoParam;
  Value value;
};

struct VariableSpec {
  std::string name;
  SlotId local = kNoSlot;
  Value init;
};

struct BuiltinSlots {
  SlotId stateTime = kNoSlot, optionTime = kNoSlot, actionDone = kNoSlot, actionAborted = kNoSlot;
  // Which of them the option writes each call: only those the program reads (a port, a script
  // or a call argument refers to them). Native conditions (`state_time > 2`) read the option's
  // clock directly, so a machine whose conditions are all native writes none.
  bool writeStateTime = true, writeOptionTime = true, writeActionDone = true,
       writeActionAborted = true;
  bool writeAny = true;  // any of the four: one test per call when, as usual, none is written
};

struct OptionSpec : NodeSpec {
  std::vector<StateSpec> states;
  std::vector<GotoSpec> common;  // the common transition
  std::uint32_t initial = 0;
  std::vector<ArgumentSpec> arguments;
  std::vector<ConstantSpec> constants;
  std::vector<VariableSpec> variables;
  BuiltinSlots builtins;
  std::unique_ptr<Behavior> create(const Instantiator& in) const override;
  void tickMemory(const MemoryRange& range) const override;
};

}  // namespace libero
