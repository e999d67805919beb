#include "testing/coverage_keys.hpp"
#include "testing/inspect.hpp"

namespace libero::testing {

std::string nodeKey(const NodeInfo& node) {
  return node.where.str() + " node " + std::string(node.id());
}

Coverage coverageItems(const Program& program, const Behavior& instance) {
  Coverage c;
  for (const NodeInfo* n : program.nodes()) c.items.insert(nodeKey(*n));
  forEachNode(instance, [&](const Behavior& b, int) {
    for (auto& k : stateKeys(b)) c.items.insert(std::move(k));
    for (auto& k : optionKeys(b)) c.items.insert(std::move(k));
  });
  return c;
}

void Coverage::merge(const Coverage& other) {
  items.insert(other.items.begin(), other.items.end());
  reached.insert(other.reached.begin(), other.reached.end());
}

std::vector<std::string> Coverage::unreached() const {
  std::vector<std::string> out;
  for (const auto& i : items)
    if (!reached.count(i)) out.push_back(i);
  return out;
}

}  // namespace libero::testing
