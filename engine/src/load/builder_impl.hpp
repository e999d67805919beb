#pragma once
#include "load/build_context.hpp"

#include <libero/check.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace libero {

// How to write a literal of `type`, for the types whose form is not obvious ("write x;y"); empty
// for the others.
std::string literalForm(ValueType type);

// Whether an attribute name can be a port (starts with a letter).
bool isPortName(std::string_view name);
// The blackboard key a port's or a remap's text names: `{key}`, `{=}` or `=` (the port's own
// name); nullopt for a literal.
// A view into `value` or `portName`.
std::optional<std::string_view> referencedKey(std::string_view value, std::string_view portName);

// The paths of a node's children, each unique among its siblings (Builder::childPath of every
// sibling at once): views into one buffer, from which the children's specs copy them.
class ChildPaths {
 public:
  ChildPaths(std::string_view parentPath, const std::vector<NodeDef>& siblings);
  std::string_view operator[](std::size_t i) const {
    const std::size_t begin = i == 0 ? 0 : ends_[i - 1];
    return std::string_view(text_).substr(begin, ends_[i] - begin);
  }

 private:
  std::string text_;  // every path, one after the other
  std::vector<std::size_t> ends_;
};

class Builder final : public BuildContext {
 public:
  Builder(const Registry& registry, BlackboardSchema& schema, ParamTable& params,
          Diagnostics& diag);

  void addDocuments(const std::vector<Document>& docs);
  // Compiles `main` (or the only/main definition); returns the finished program, or null.
  // `mainWhere`: where `main` was named outside the documents, if it was (line 0: it was not).
  std::shared_ptr<const Program> build(const std::vector<Document>& docs, const std::string& main,
                                       const SourceLocation& mainWhere = {});
  // `libero check`: the main as build() compiles it, then every definition of the documents
  // read from `files` that it does not reach (builder_check.cpp).
  CheckSummary check(const std::vector<Document>& docs, const std::vector<std::string>& files,
                     const std::string& main);

  Diagnostics& diag() override { return diag_; }
  const Registry& registry() const override { return registry_; }
  BlackboardSchema& schema() override { return schema_; }
  ParamTable& params() override { return params_; }
  const NodeSpec* compileNode(const NodeDef& def, std::string_view path) override;
  std::string childPath(std::string_view parentPath, const std::vector<NodeDef>& siblings,
                        std::size_t i) const override;
  const NodeSpec* compileReference(const std::string& id, const NodeDef& callSite,
                                   std::string_view path) override;
  const NodeDef* definition(const std::string& id) const override;
  SlotId key(std::string_view key, ValueType type, const SourceLocation& where) override;
  SlotId localKey(const std::string& key, ValueType type, const SourceLocation& where) override;
  void pushScope(const std::string& prefix, std::map<std::string, Remap> remaps,
                 bool autoremap) override;
  void popScope() override;
  void declareArgument(const std::string& name) override;
  std::span<PortBinding> bindPorts(const NodeManifest& manifest, const NodeDef& def,
                                   const std::vector<std::string>& extraAttributes) override;
  void expression(const std::string& text, const SourceLocation& where, ExpressionUse use,
                  const Expression** target) override;
  void hooks(const NodeDef& def, NodeSpec& spec) override;
  void addChild(NodeSpec& parent, const NodeSpec* child) override {
    parent.addChild(child, data_->arena);
  }
  void whenBuilt(std::function<void()> f) override { whenBuilt_.push_back(std::move(f)); }
  bool isReferenced(SlotId slot) const override {
    return slot < referenced_.size() && referenced_[slot];
  }

 protected:
  void fillInfo(NodeSpec& spec, const NodeDef& def, const std::string& id,
                std::string_view path) override;
  void* specMemory(std::size_t size, std::size_t align) override;
  void adopt(NodeSpec* spec) override;
  // `text` and a view of it kept in the program's arena, once for the many nodes that share a
  // name or a kind.
  const std::string_view* keep(std::string_view text);
  // Each node's parent and path segment, from the whole paths fillInfo noted (build() only).
  void placePaths();

 private:
  static constexpr std::size_t kNoCall = ~std::size_t{0};
  struct ScopeFrame {
    std::string prefix;
    std::map<std::string, Remap> remaps;
    bool autoremap = false;
    // Keys declared with localKey: they shadow remaps and autoremap (an option's state_time
    // must not resolve to the caller's under _autoremap).
    std::set<std::string> locals;
    // The CallUse of the <SubTree> call that made this scope (index into calls_), kNoCall for
    // a call without remaps and for scopes that no call made. An index, not a pointer: script
    // compilation resolves names in copies of the frames (PendingExpression::scopes).
    std::size_t call = kNoCall;
  };
  // What one <SubTree> call's remaps are checked against once the program is compiled (scripts
  // too): the names looked up in its scope, and those the definition declares. A remap that is
  // neither is a mistake of the caller (docs/trees.md, SubTree remapping).
  struct CallUse {
    std::string id;
    std::vector<std::pair<std::string, SourceLocation>> given;  // the call's remap attributes
    std::set<std::string> used;      // looked up in the call's scope, except world keys
    std::set<std::string> declared;  // TreeNodesModel ports, state machine arguments
    bool errorsInside = false;       // the definition had errors, which may hide a use
  };
  // A script waiting for the whole program, so that it may read keys declared after it.
  struct PendingExpression {
    std::string text;
    SourceLocation where;
    ExpressionUse use;
    const Expression** target;
    ScriptNames names;
    std::vector<ScopeFrame> scopes;  // the scope chain where it was written
  };

  struct KindLookup {
    const NodeCompiler* compiler = nullptr;
    const NodeKind* kind = nullptr;
  };
  const KindLookup& lookUp(const std::string& id);

  SlotId resolve(std::size_t level, std::string_view key, ValueType type,
                 const SourceLocation& where, bool create);
  void noteUse(const ScopeFrame& frame, const std::string& name);
  void passOn(std::string_view key);
  static bool readRemaps(const NodeDef& callSite, std::map<std::string, Remap>& remaps);
  std::size_t beginCall(const std::string& id, const NodeDef& callSite,
                        const std::map<std::string, Remap>& remaps);
  [[gnu::cold]] void reportUnusedRemaps();
  SlotId literalSlot(const std::string& local, const Remap& remap, ValueType type,
                     const SourceLocation& where);
  SlotId declareChecked(std::string_view qualified, ValueType type, Scope scope,
                        const SourceLocation& where);
  void applyModel(const std::string& id, const NodeDef& callSite,
                  std::map<std::string, Remap>& remaps, bool autoremap);
  // Error paths, cold: marked so that compileNode, which calls them, stays as it was inlined.
  [[gnu::cold]] void reportChoice(const NodeManifest& manifest, const PortSpec& port,
                                  const std::string& text, const SourceLocation& where);
  [[gnu::cold]] void reportUnknownKind(const NodeDef& def, const std::string& id);
  [[gnu::cold]] void checkBelowUnknown(const NodeDef& def, std::string_view path);
  bool chooseMain(const std::vector<Document>& docs, const std::string& mainName, bool library,
                  std::string& main, const SourceLocation& mainWhere = {});
  void compileAlone(const std::string& id, const NodeDef& def);
  void compilePending();
  void finish();
  ScriptCompiler& scripts();
  std::vector<std::string> definitionIds() const;

  const Registry& registry_;
  BlackboardSchema& schema_;
  ParamTable& params_;
  Diagnostics& diag_;
  std::unique_ptr<ProgramData> data_;
  Arena paths_;                                      // every node's whole path, until placePaths
  std::array<const std::string_view*, 256> kept_{};  // see keep: a cache, not a set (a miss copies)
  const std::string_view* lastKept_ = &NodeInfo::kNoText;
  std::map<std::string, const NodeDef*> definitions_;
  std::map<std::string, const NodeDef*> models_;
  std::unordered_map<std::string, KindLookup> kinds_;                   // by node ID: see lookUp
  const std::pair<const std::string, KindLookup>* lastKind_ = nullptr;  // lookUp's last answer
  std::vector<ScopeFrame> scopes_;
  std::vector<CallUse> calls_;      // by ScopeFrame::call
  std::vector<std::string> stack_;  // definitions being compiled, for cycle detection
  // Every definition compileReference compiled, from anywhere: what a check need not compile on
  // its own.
  std::unordered_set<const NodeDef*> reached_;
  std::unordered_set<std::string> reportedClashes_;      // see declareChecked
  std::unordered_set<std::string> reportedLiterals_;     // remap literals reported (literalSlot)
  std::vector<std::optional<SourceLocation>> firstUse_;  // by SlotId: where the build first used it
  std::vector<PendingExpression> pending_;
  std::vector<bool> referenced_;  // by SlotId: see isReferenced
  static constexpr std::size_t kMaxProgramNodes = 200'000;
  bool tooLarge_ = false;        // reported once
  std::size_t specsBefore_ = 0;  // specs made before the definition being compiled alone
  std::vector<std::function<void()>> whenBuilt_;
  void markReferenced(SlotId slot);
};

}  // namespace libero
