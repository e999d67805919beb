#pragma once
#include <libero/behavior.hpp>
#include <libero/definition.hpp>
#include <libero/error.hpp>
#include <libero/manifest.hpp>

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace libero {

using NodeFactory = std::function<std::unique_ptr<Behavior>(NodeConfig&)>;

// A node kind's own load-time checks beyond names, types and child counts (for example "msec
// must not be negative", "success_count exceeds the number of children"). Called by the builder
// after the element's ports are bound; reports problems into diag at the element's locations.
using NodeCheck = std::function<void(const NodeDef& element, std::span<const PortBinding> ports,
                                     Diagnostics& diag)>;

struct NodeKind {
  NodeManifest manifest;
  NodeFactory factory;
  NodeCheck check;  // optional
};

// Every node kind the builder can bind a name to: the engine's built-in nodes and the skills of
// the loaded plugins (or of a test, registered in-process). The registry outlives every program
// built from it.
class Registry {
 public:
  // Returns false (and changes nothing) if the id is taken; error says by whom.
  bool add(NodeManifest manifest, NodeFactory factory, std::string* error = nullptr);
  bool add(NodeKind kind, std::string* error = nullptr);

  template <class T>
  bool addSkill(NodeManifest manifest, std::string* error = nullptr) {
    return add(
        std::move(manifest),
        [](NodeConfig& c) -> std::unique_ptr<Behavior> { return std::make_unique<T>(c); }, error);
  }

  const NodeKind* find(const std::string& id) const;
  std::vector<std::string> ids() const;
  const std::map<std::string, NodeKind>& kinds() const { return kinds_; }

 private:
  std::map<std::string, NodeKind> kinds_;
};

// Registers the engine's built-in behaviour-tree nodes (Sequence, Fallback, ...).
void registerBuiltinNodes(Registry& registry);

}  // namespace libero
