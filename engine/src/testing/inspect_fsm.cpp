#include "fsm/option.hpp"
#include "testing/inspect.hpp"

namespace libero::testing {

namespace {
const Option* asOption(const Behavior& b) { return dynamic_cast<const Option*>(&b); }
}  // namespace

bool isStateMachine(const Behavior& b) { return asOption(b) != nullptr; }

std::vector<std::string> stateNames(const Behavior& machine) {
  std::vector<std::string> out;
  if (const Option* o = asOption(machine))
    for (const auto& s : o->spec().states) out.push_back(s.name);
  return out;
}

const std::string* stateIn(const Behavior& machine, std::uint64_t cycle) {
  const Option* o = asOption(machine);
  if (!o || o->lastCalledCycle() != cycle) return nullptr;
  return &o->state().name;
}

int stateIndexIn(const Behavior& machine, std::uint64_t cycle) {
  const Option* o = asOption(machine);
  if (!o || o->lastCalledCycle() != cycle) return -1;
  return static_cast<int>(&o->state() - o->spec().states.data());
}

std::vector<std::string> stateKeys(const Behavior& machine) {
  std::vector<std::string> out;
  if (const Option* o = asOption(machine))
    for (const auto& s : o->spec().states)
      out.push_back(s.where.str() + " state " + s.name + " of " + std::string(machine.info().id()));
  return out;
}

}  // namespace libero::testing
