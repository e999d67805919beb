#pragma once
// Each built-in tree node kind lives in its own file under tree/ (controls, decorators, leaves)
// and contributes its NodeKind (manifest + factory + load-time checks) to the list in
// node_list.cpp.
#include <libero/registry.hpp>

#include <string>
#include <vector>

namespace libero {

std::vector<NodeKind> builtinTreeNodes();
// True for the IDs of the built-in tree nodes (Sequence, Repeat, ...).
bool isBuiltinTreeNode(std::string_view id);

// Manifest helpers shared by the node files.
NodeManifest controlManifest(std::string id, std::string description,
                             std::vector<PortSpec> ports = {});
NodeManifest decoratorManifest(std::string id, std::string description,
                               std::vector<PortSpec> ports = {});
NodeManifest leafManifest(std::string id, NodeCategory category, std::string description,
                          std::vector<PortSpec> ports = {});

template <class T>
NodeKind kindOf(NodeManifest manifest, NodeCheck check = {}) {
  manifest.plugin = "builtin";
  return {std::move(manifest),
          [](NodeConfig& c) -> std::unique_ptr<Behavior> { return std::make_unique<T>(c); },
          std::move(check)};
}

// Load-time checks shared by several kinds.
// Integer literals of these ports must not be negative (BT.CPP's unsigned msec ports).
NodeCheck nonNegativeLiterals(std::vector<std::string> ports);
// The location of a port's attribute, or of the element when the port took its default.
SourceLocation portLocation(const NodeDef& element, const std::string& port);
// The bound literal of an integer port, or null when it reads the blackboard.
const std::int64_t* intLiteral(std::span<const PortBinding> ports, const std::string& port);

// One function per node file.
NodeKind sequenceNode();
NodeKind asyncSequenceNode();
NodeKind sequenceWithMemoryNode();
NodeKind fallbackNode();
NodeKind asyncFallbackNode();
NodeKind reactiveSequenceNode();
NodeKind reactiveFallbackNode();
NodeKind parallelNode();
NodeKind parallelAllNode();
NodeKind ifThenElseNode();
NodeKind whileDoElseNode();
std::vector<NodeKind> switchNodes();  // Switch2 .. Switch6
NodeKind tryCatchNode();

NodeKind inverterNode();
NodeKind forceSuccessNode();
NodeKind forceFailureNode();
NodeKind keepRunningUntilFailureNode();
NodeKind repeatNode();
NodeKind retryUntilSuccessfulNode();
NodeKind timeoutNode();
NodeKind delayNode();
NodeKind runOnceNode();

NodeKind alwaysSuccessNode();
NodeKind alwaysFailureNode();
NodeKind setBlackboardNode();
NodeKind sleepNode();

}  // namespace libero
