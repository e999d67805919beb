#pragma once
#include <libero/behavior.hpp>
#include <libero/blackboard.hpp>
#include <libero/definition.hpp>
#include <libero/error.hpp>
#include <libero/params.hpp>
#include <libero/registry.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace libero {

struct ProgramData;

// A built, validated behaviour: every name resolved against the registry, every port bound to a
// slot or a literal, every script compiled. It never changes after it is built (a reload builds
// a new one) and any number of robots can run instances of it.
class Program {
 public:
  explicit Program(std::unique_ptr<ProgramData> data);
  ~Program();

  // A fresh runtime instance of the main behaviour for one robot.
  std::unique_ptr<Behavior> instantiate() const;
  // A fresh instance of any top-level definition this program compiled (for tests), or null.
  std::unique_ptr<Behavior> instantiate(const std::string& definitionId) const;
  // A fresh instance of the subtree of the main behaviour rooted at `node` (one of nodes()),
  // or null when `node` is not this program's: what a hot reload puts in place of a changed
  // node, made without the rest of the program.
  std::unique_ptr<Behavior> instantiate(const NodeInfo& node) const;
  // Calls `range` with each block of this program's memory that a tick of an instance of the
  // subtree at `node` reads (port bindings and literals, in the program, not in the instance):
  // what a hot reload prefetches before a fresh subtree's first tick. Nothing when `node` is not
  // this program's.
  void tickMemory(const NodeInfo& node,
                  const std::function<void(const void*, std::size_t)>& range) const;

  const std::string& mainId() const;
  // Every node, in pre-order of the main behaviour (subtrees expanded).
  const std::vector<const NodeInfo*>& nodes() const;
  // Whether `id` names a top-level definition this program compiled: a node of that kind is a
  // reference to it (a SubTree, a state machine, an arbitrator) and opens a blackboard scope.
  bool defines(const std::string& id) const;
  // Every file the program was built from (main file and includes), for reload watching.
  const std::vector<std::string>& files() const;

 private:
  std::unique_ptr<ProgramData> data_;
};

// Builds the program whose root is `main` (empty: the documents' main tree, or their only
// definition) from already-read documents. Keys are declared in `schema`, parameters of the
// skills used in `params`. Returns null and fills `diag` with every problem found.
std::shared_ptr<const Program> buildProgram(const Registry& registry, BlackboardSchema& schema,
                                            ParamTable& params,
                                            const std::vector<Document>& documents,
                                            const std::string& main, Diagnostics& diag);
// The same, with where `main` was written (a role file's `main:`): the place of the error when no
// definition has that ID.
std::shared_ptr<const Program> buildProgram(const Registry& registry, BlackboardSchema& schema,
                                            ParamTable& params,
                                            const std::vector<Document>& documents,
                                            const std::string& main,
                                            const SourceLocation& mainWhere, Diagnostics& diag);

}  // namespace libero
