#pragma once
// What a formalism's compiler may use while the builder compiles a program: diagnostics, the
// registry, blackboard scopes, port binding, node compilation and deferred script compilation.
#include <libero/definition.hpp>
#include <libero/registry.hpp>

#include "load/spec.hpp"
#include "script/script_compiler.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace libero {

class BuildContext;

// Compiles one top-level definition (`<BehaviorTree>`, `<StateMachine>`, `<Arbitrator>`)
// where it is referenced. `callSite` is the referencing element (or the definition itself for
// the main behaviour); `path` the path the definition's node gets. The builder has already
// pushed the definition's blackboard scope with the call site's remapping.
using DefinitionCompiler = std::function<const NodeSpec*(
    const NodeDef& definition, const NodeDef& callSite, std::string_view path, BuildContext& ctx)>;

// A remapping of one key of a scope: to a key of the parent scope, or to a literal.
struct Remap {
  std::string parentKey;  // used when !isLiteral
  std::string literal;
  bool isLiteral = false;
  SourceLocation where;
};

class BuildContext {
 public:
  virtual ~BuildContext() = default;

  virtual Diagnostics& diag() = 0;
  virtual const Registry& registry() const = 0;
  virtual BlackboardSchema& schema() = 0;
  virtual ParamTable& params() = 0;

  // Compiles any node element: a registered kind (compact or explicit form) or a `<SubTree>`
  // reference. Returns null after adding diagnostics.
  virtual const NodeSpec* compileNode(const NodeDef& def, std::string_view path) = 0;
  // The path of the i-th child element among `siblings`, unique among them.
  virtual std::string childPath(std::string_view parentPath, const std::vector<NodeDef>& siblings,
                                std::size_t i) const = 0;
  // Compiles a reference to a top-level definition with remapped ports (`<SubTree ID=...>`).
  virtual const NodeSpec* compileReference(const std::string& id, const NodeDef& callSite,
                                           std::string_view path) = 0;
  // The top-level definition with this ID, or null.
  virtual const NodeDef* definition(const std::string& id) const = 0;

  // A spec owned by the program being built; fills NodeInfo (id, name, location, fingerprint)
  // from the element; the path becomes the node's parent and segment when the build ends.
  template <class S>
  S* makeSpec(const NodeDef& def, const std::string& id, std::string_view path) {
    S* spec = new (specMemory(sizeof(S), alignof(S))) S();
    adopt(spec);  // the program destroys it from here on
    fillInfo(*spec, def, id, path);
    return spec;
  }

  // Runs `f` once the whole program is compiled (deferred scripts too), before the build
  // returns: for decisions that need the whole program, such as isReferenced.
  virtual void whenBuilt(std::function<void()> f) = 0;
  // Whether a port binding, a script or a key() call of this program refers to `slot`. Complete
  // only in whenBuilt; localKey declarations do not count.
  virtual bool isReferenced(SlotId slot) const = 0;

  // Blackboard: the slot of `key` in the current scope, created if needed, with type checks
  // reported at `where`. kNoSlot after a diagnostic.
  virtual SlotId key(std::string_view key, ValueType type, const SourceLocation& where) = 0;
  // Declares a key private to the current scope (option arguments, state_time, ...).
  virtual SlotId localKey(const std::string& key, ValueType type, const SourceLocation& where) = 0;
  virtual void pushScope(const std::string& prefix, std::map<std::string, Remap> remaps,
                         bool autoremap) = 0;
  virtual void popScope() = 0;
  // Names an argument that the definition being compiled takes from its call site (a state
  // machine's <Argument>): the call may give it even where nothing looks it up, and a misspelt
  // call-site attribute is offered it as a suggestion.
  virtual void declareArgument(const std::string& name) = 0;

  // Binds every port of `manifest` from the element's attributes (literals, {key}, defaults)
  // and reports unknown attributes, missing required ports, bad literals and type clashes. The
  // bindings are constructed in the program's arena (one allocation per port list was a tenth of
  // a build's allocations); the spec that keeps them destroys them.
  virtual std::span<PortBinding> bindPorts(
      const NodeManifest& manifest, const NodeDef& def,
      const std::vector<std::string>& extraAttributes = {}) = 0;

  // Parses a script now (syntax errors are reported at once), declares what it writes, and
  // compiles it when the whole program is known; *target is set then. Unknown names are
  // reported with a suggestion.
  virtual void expression(const std::string& text, const SourceLocation& where, ExpressionUse use,
                          const Expression** target) = 0;
  // The pre/post-condition attributes of an element (_skipIf, _while, _onHalted, ...).
  virtual void hooks(const NodeDef& def, NodeSpec& spec) = 0;
  // Appends `child` to the children of `parent`, a spec of this build.
  virtual void addChild(NodeSpec& parent, const NodeSpec* child) = 0;

 protected:
  virtual void fillInfo(NodeSpec& spec, const NodeDef& def, const std::string& id,
                        std::string_view path) = 0;
  // Memory for a spec in the program's arena, and the program taking ownership of the spec
  // constructed there.
  virtual void* specMemory(std::size_t size, std::size_t align) = 0;
  virtual void adopt(NodeSpec* spec) = 0;
};

// Registers a compiler for a top-level definition tag. The engine's formalisms register
// theirs (BehaviorTree here, StateMachine in fsm/, Arbitrator in bdi/).
void registerDefinitionCompiler(const std::string& tag, DefinitionCompiler compiler);
const DefinitionCompiler* findDefinitionCompiler(const std::string& tag);
std::vector<std::string> definitionTags();

// Compiles a node kind that needs the build context itself (Script, Condition, Precondition:
// nodes whose attributes are scripts), where the registry's manifest-and-factory is not enough.
using NodeCompiler = std::function<const NodeSpec*(const NodeDef& def, const std::string& id,
                                                   std::string_view path, BuildContext& ctx)>;
void registerNodeCompiler(const std::string& id, NodeCompiler compiler);
const NodeCompiler* findNodeCompiler(const std::string& id);
std::vector<std::string> nodeCompilerIds();

// Attribute names every element may carry that are not ports.
bool isReservedAttribute(std::string_view name);
// The BehaviorTree.CPP pre/post-condition attribute names.
bool isHookAttribute(std::string_view name);

}  // namespace libero
