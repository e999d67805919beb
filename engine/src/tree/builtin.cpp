// The built-in behaviour-tree nodes, registered under their BehaviorTree.CPP v4 names.
#include <libero/registry.hpp>

#include "tree/nodes.hpp"

namespace libero {

void registerBuiltinNodes(Registry& registry) {
  for (auto& kind : builtinTreeNodes()) registry.add(std::move(kind));
}

}  // namespace libero
