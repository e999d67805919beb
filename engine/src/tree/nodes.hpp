#pragma once
// Each built-in tree node kind lives in its own file under tree/ (controls, decorators, leaves)
// and contributes its NodeKind (manifest + factory) to this list.
#include <libero/registry.hpp>

#include <vector>

namespace libero {

std::vector<NodeKind> builtinTreeNodes();

// Manifest helpers shared by the node files.
NodeManifest controlManifest(std::string id, std::string description, std::vector<PortSpec> ports = {});
NodeManifest decoratorManifest(std::string id, std::string description, std::vector<PortSpec> ports = {});
NodeManifest leafManifest(std::string id, NodeCategory category, std::string description,
                          std::vector<PortSpec> ports = {});

template <class T>
NodeKind kindOf(NodeManifest manifest) {
  manifest.plugin = "builtin";
  return {std::move(manifest), [](NodeConfig& c) -> std::unique_ptr<Behavior> { return std::make_unique<T>(c); }};
}

}  // namespace libero
