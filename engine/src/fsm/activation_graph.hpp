#pragma once
// CABSL's activation graph: which options ran in the last cycle, in call order (parents before
// their sub-options), with their state, times and arguments. Built on request from an instance,
// so the tick itself formats nothing.
#include <libero/behavior.hpp>
#include <libero/blackboard.hpp>

#include <string>
#include <vector>

namespace libero {

struct ActivationEntry {
  std::string option;  // the StateMachine ID
  std::string path;    // the option's node path
  int depth = 1;       // 1 for the outermost option; counts options only
  std::string state;
  double optionTime = 0;  // seconds of the platform clock
  double stateTime = 0;
  // "name = value" for each argument whose value differs from its default (as CABSL), and,
  // when a blackboard is given, for each state variable.
  std::vector<std::string> arguments;
};

// The options of `root`'s instance that were called in the most recent cycle any of them ran.
std::vector<ActivationEntry> activationGraph(const Behavior& root,
                                             const Blackboard* blackboard = nullptr);

}  // namespace libero
