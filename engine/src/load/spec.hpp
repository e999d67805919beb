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

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace libero {

class ScriptCompiler;
struct NodeSpec;

// Makes the runtime objects of one instance.
class Instantiator {
 public:
  explicit Instantiator(const ProgramData& program);
  std::unique_ptr<Behavior> make(const NodeSpec& spec) const;
  std::vector<std::unique_ptr<Behavior>> makeChildren(const NodeSpec& spec) const;
  const ParamTable& params() const { return params_; }

 private:
  const ParamTable& params_;
  const std::unordered_map<const NodeSpec*, NodeHooks*>& hooks_;
};

struct NodeSpec {
  NodeInfo info;
  virtual ~NodeSpec() = default;
  virtual std::unique_ptr<Behavior> create(const Instantiator& in) const = 0;
  // Whether the program must run this spec's destructor: false for a spec that owns nothing
  // outside the arena.
  virtual bool ownsMemory() const { return true; }
  // What an instance's tick reads of this spec outside the instance (Program::tickMemory).
  using MemoryRange = std::function<void(const void*, std::size_t)>;
  virtual void tickMemory(const MemoryRange& range) const { (void)range; }

  std::span<const NodeSpec* const> children() const { return {childAt_, childCount_}; }
  // The children, when they are known at once: an array of exactly their number in `arena`.
  void setChildren(std::span<const NodeSpec* const> all, Arena& arena);
  // One more child, for compilers that find them one by one: a full array is moved to one of
  // the next power of two in size.
  void addChild(const NodeSpec* child, Arena& arena);

 private:
  // In the program's arena, as the spec. A pointer and a count, not a std::vector (24 bytes, a
  // heap block for every node with children), and their 12 bytes leave room for a subclass's
  // first 4 (KindSpec's port count).
  const NodeSpec** childAt_ = nullptr;
  std::uint32_t childCount_ : 31 = 0;
  // The array has room for exactly childCount_ (setChildren); otherwise for the power of two at
  // or above it.
  std::uint32_t exact_ : 1 = 0;
};

// A node of a registered kind: ports bound, children compiled.
struct KindSpec : NodeSpec {
 private:
  // First, in the 4 bytes NodeSpec leaves at its end: a span was 16 bytes, these are 12.
  std::uint32_t portCount_ = 0;
  PortBinding* portAt_ = nullptr;

 public:
  // Constructed in the program's arena by bindPorts, as their literals, which hold strings.
  std::span<PortBinding> ports() const { return {portAt_, portCount_}; }
  void setPorts(std::span<PortBinding> ports) {
    portAt_ = ports.data();
    portCount_ = static_cast<std::uint32_t>(ports.size());
  }
  const NodeKind* kind = nullptr;
  ~KindSpec() override {
    static_assert(std::is_trivially_destructible_v<PortBinding>);
    for (const PortBinding& p : ports())
      if (const Value* v = p.literalValue()) std::destroy_at(v);
  }
  std::unique_ptr<Behavior> create(const Instantiator& in) const override;
  void tickMemory(const MemoryRange& range) const override;
  bool ownsMemory() const override {
    for (const PortBinding& p : ports())
      if (p.literalValue()) return true;
    return false;
  }
};
static_assert(sizeof(void*) != 8 || sizeof(KindSpec) == 104, "the spec of most nodes of a program");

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
  // The specs constructed in the arena that ~ProgramData destroys: all of them while the program
  // is built, then only those that own memory outside it (Builder::build). Destroying a spec
  // that owns none would do nothing, and a pointer to each was 8 bytes a node.
  std::vector<NodeSpec*> specs;
  // The pre/post-condition scripts of the few nodes that have any (in the arena): a pointer in
  // every spec was 8 bytes a node.
  std::unordered_map<const NodeSpec*, NodeHooks*> hooks;
  ~ProgramData();
};

}  // namespace libero
