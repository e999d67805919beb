#pragma once
// What the scenario runner reads of state machines and arbitrators at run time, behind
// functions so that the runner depends on neither formalism's headers (inspect_fsm.cpp,
// inspect_bdi.cpp).
#include <libero/behavior.hpp>

#include <string>
#include <vector>

namespace libero::testing {

// State machines (CABSL options).
bool isStateMachine(const Behavior& b);
std::vector<std::string> stateNames(const Behavior& machine);
// The state if the machine was called in `cycle`, else null.
const std::string* stateIn(const Behavior& machine, std::uint64_t cycle);
// "file:line:col state NAME of MACHINE" for every state (coverage items), and the current one.
std::vector<std::string> stateKeys(const Behavior& machine);
int stateIndexIn(const Behavior& machine, std::uint64_t cycle);  // -1 when not called

// Arbitrators.
bool isArbitrator(const Behavior& b);
std::vector<std::string> optionNames(const Behavior& arbitrator);
// The intention's name, or "none".
std::string intentionOf(const Behavior& arbitrator);
int intentionIndex(const Behavior& arbitrator);  // -1: none
std::vector<std::string> optionKeys(const Behavior& arbitrator);

}  // namespace libero::testing
