#pragma once
// Coverage items of a program: its nodes, its state machines' states and its arbitrators'
// options, each keyed by where it is written so that items of the same file merge across
// scenarios.
#include <libero/program.hpp>
#include <libero/scenario.hpp>

namespace libero::testing {

std::string nodeKey(const NodeInfo& node);
Coverage coverageItems(const Program& program, const Behavior& instance);

}  // namespace libero::testing
