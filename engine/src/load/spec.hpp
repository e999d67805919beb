#pragma once
// The inside of a Program: one NodeSpec per node, each knowing how to make its Behavior.
// Formalisms (tree/, fsm/, bdi/) add their own NodeSpec kinds; KindSpec covers every node
// kind of the registry (built-in tree nodes and skills).
#include "load/arena.hpp"

#include <libero/behavior.hpp>
#include <libero/node.hpp>
#include <libero/params.hpp>
#include <libero/program.hpp>
#include <libero/registry.hpp>

#include <map>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace libero {

class ScriptCompiler;
struct NodeSpec;

// Makes the runtime objects of one instance.
class Instantiator {
 public:
  explicit Instantiator(const ParamTable& params) : params_(params) {}
  std::unique_ptr<Behavior> make(const NodeSpec& spec) const;
  std::vector<std::unique_ptr<Behavior>> makeChildren(const NodeSpec& spec) const;
  const ParamTable& params() const { return params_; }

 private:
  const ParamTable& params_;
};

struct NodeSpec {
  NodeInfo info;
  NodeHooks* hooks = nullptr;  // in the program's arena; null for the many nodes without any
  std::vector<const NodeSpec*> children;
  virtual ~NodeSpec() = default;
  virtual std::unique_ptr<Behavior> create(const Instantiator& in) const = 0;
};

// A node of a registered kind: ports bound, children compiled.
struct KindSpec : NodeSpec {
  const NodeKind* kind = nullptr;
  // Constructed in the program's arena by bindPorts, as their literals, which hold strings.
  std::span<PortBinding> ports;
  ~KindSpec() override {
    static_assert(std::is_trivially_destructible_v<PortBinding>);
    for (const PortBinding& p : ports)
      if (const Value* v = p.literalValue()) std::destroy_at(v);
  }
  std::unique_ptr<Behavior> create(const Instantiator& in) const override;
};

struct ProgramData {
  std::string mainId;
  const NodeSpec* root = nullptr;
  std::map<std::string, const NodeSpec*> definitions;  // top-level definitions compiled, by ID
  std::vector<const NodeInfo*> nodes;
  std::vector<std::string> files;
  const ParamTable* params = nullptr;
  std::unique_ptr<ScriptCompiler> scripts;  // owns every compiled expression
  // Every spec, constructed in one arena: a build makes one per node, and a heap block each
  // cost an allocation per node and scattered the specs over memory.
  Arena arena;
  std::vector<NodeSpec*> specs;  // constructed in arena; destroyed by ~ProgramData
  ~ProgramData();
};

}  // namespace libero
