// The list of built-in behaviour-tree node kinds and the manifest helpers they share.
#include "tree/nodes.hpp"

#include <set>

namespace libero {

NodeManifest controlManifest(std::string id, std::string description, std::vector<PortSpec> ports) {
  return {std::move(id),
          NodeCategory::Control,
          std::move(description),
          std::move(ports),
          {},
          "builtin",
          1,
          -1};
}

NodeManifest decoratorManifest(std::string id, std::string description,
                               std::vector<PortSpec> ports) {
  return {std::move(id),
          NodeCategory::Decorator,
          std::move(description),
          std::move(ports),
          {},
          "builtin",
          1,
          1};
}

NodeManifest leafManifest(std::string id, NodeCategory category, std::string description,
                          std::vector<PortSpec> ports) {
  return {std::move(id), category, std::move(description), std::move(ports), {}, "builtin", 0, 0};
}

SourceLocation portLocation(const NodeDef& element, const std::string& port) {
  const AttributeDef* a = element.attribute(port);
  return a ? a->where : element.where;
}

const std::int64_t* intLiteral(std::span<const PortBinding> ports, const std::string& port) {
  for (const auto& b : ports)
    if (b.name() == port && b.slot() == kNoSlot) return std::get_if<std::int64_t>(&b.literal());
  return nullptr;
}

NodeCheck nonNegativeLiterals(std::vector<std::string> names) {
  return [names = std::move(names)](const NodeDef& def, std::span<const PortBinding> ports,
                                    Diagnostics& diag) {
    for (const auto& name : names) {
      const std::int64_t* v = intLiteral(ports, name);
      if (v && *v < 0)
        diag.error(portLocation(def, name),
                   "'" + std::to_string(*v) + "' is not a valid value for port '" + name +
                       "' of '" + def.tag + "': it must not be negative",
                   "0 or more milliseconds");
    }
  };
}

std::vector<NodeKind> builtinTreeNodes() {
  std::vector<NodeKind> all;
  // Controls
  all.push_back(sequenceNode());
  all.push_back(asyncSequenceNode());
  all.push_back(sequenceWithMemoryNode());
  all.push_back(fallbackNode());
  all.push_back(asyncFallbackNode());
  all.push_back(reactiveSequenceNode());
  all.push_back(reactiveFallbackNode());
  all.push_back(parallelNode());
  all.push_back(parallelAllNode());
  all.push_back(ifThenElseNode());
  all.push_back(whileDoElseNode());
  for (auto& k : switchNodes()) all.push_back(std::move(k));
  all.push_back(tryCatchNode());
  // Decorators
  all.push_back(inverterNode());
  all.push_back(forceSuccessNode());
  all.push_back(forceFailureNode());
  all.push_back(keepRunningUntilFailureNode());
  all.push_back(repeatNode());
  all.push_back(retryUntilSuccessfulNode());
  all.push_back(timeoutNode());
  all.push_back(delayNode());
  all.push_back(runOnceNode());
  // Leaves
  all.push_back(alwaysSuccessNode());
  all.push_back(alwaysFailureNode());
  all.push_back(setBlackboardNode());
  all.push_back(sleepNode());
  return all;
}

bool isBuiltinTreeNode(std::string_view id) {
  static const std::set<std::string, std::less<>> ids = [] {
    std::set<std::string, std::less<>> s;
    for (const auto& k : builtinTreeNodes()) s.insert(k.manifest.id);
    return s;
  }();
  return ids.count(id) > 0;
}

}  // namespace libero
