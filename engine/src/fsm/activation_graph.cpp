#include "fsm/activation_graph.hpp"

#include "fsm/option.hpp"

namespace libero {

namespace {

void latestCycle(const Behavior& b, std::uint64_t& latest, bool& any) {
  if (auto* o = dynamic_cast<const Option*>(&b); o && o->lastCalledCycle() != Option::kNever) {
    if (!any || o->lastCalledCycle() > latest) latest = o->lastCalledCycle();
    any = true;
  }
  for (const auto& c : b.children()) latestCycle(*c, latest, any);
}

void collect(const Behavior& b, std::uint64_t cycle, int depth, const Blackboard* bb,
             std::vector<ActivationEntry>& out) {
  const auto* o = dynamic_cast<const Option*>(&b);
  if (o && o->lastCalledCycle() == cycle) {
    ActivationEntry e;
    e.option = o->info().id();
    e.path = o->info().path();
    e.depth = depth + 1;
    e.state = o->state().name;
    e.optionTime = o->optionTime();
    e.stateTime = o->stateTime();
    const OptionSpec& spec = o->spec();
    for (std::size_t i = 0; i < spec.arguments.size(); ++i) {
      const Value& v = o->argumentValues()[i];
      if (spec.arguments[i].hasDefault && v == spec.arguments[i].fallback) continue;
      e.arguments.push_back(spec.arguments[i].name + " = " + formatValue(v));
    }
    if (bb)
      for (const auto& v : spec.variables)
        e.arguments.push_back(v.name + " = " + formatValue(bb->value(v.local)));
    out.push_back(std::move(e));
    ++depth;
  }
  for (const auto& c : b.children()) collect(*c, cycle, depth, bb, out);
}

}  // namespace

std::vector<ActivationEntry> activationGraph(const Behavior& root, const Blackboard* blackboard) {
  std::uint64_t cycle = 0;
  bool any = false;
  latestCycle(root, cycle, any);
  std::vector<ActivationEntry> out;
  if (any) collect(root, cycle, 0, blackboard, out);
  return out;
}

}  // namespace libero
