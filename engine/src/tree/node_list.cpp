#include "tree/controls/sequence.hpp"
#include "tree/nodes.hpp"

namespace libero {

NodeManifest controlManifest(std::string id, std::string description, std::vector<PortSpec> ports) {
  NodeManifest m{std::move(id), NodeCategory::Control, std::move(description), std::move(ports), {}, "builtin", 1, -1};
  return m;
}

NodeManifest decoratorManifest(std::string id, std::string description, std::vector<PortSpec> ports) {
  return {std::move(id), NodeCategory::Decorator, std::move(description), std::move(ports), {}, "builtin", 1, 1};
}

NodeManifest leafManifest(std::string id, NodeCategory category, std::string description, std::vector<PortSpec> ports) {
  return {std::move(id), category, std::move(description), std::move(ports), {}, "builtin", 0, 0};
}

std::vector<NodeKind> builtinTreeNodes() {
  std::vector<NodeKind> all;
  all.push_back(kindOf<Sequence>(controlManifest("Sequence", "Ticks children in order; fails at the first failure")));
  return all;
}

}  // namespace libero
