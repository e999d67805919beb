#pragma once
// Hot reload by editing the running instance in place (docs/reload.md, "The swap"): the
// matching rule of adopt.hpp, planned on the worker from the two programs, applied at the swap
// by touching only what changed. The running instance stays; every node whose old object may
// stand for the new node (same path, kind and fingerprint, a leaf or a reusable inner node
// whose children line up) keeps its object; only the other nodes are replaced by fresh ones
// made on the worker, and unchanged old nodes under a replaced one are grafted into it.
#include <libero/agent.hpp>
#include <libero/behavior.hpp>
#include <libero/program.hpp>

#include "reload/warm.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace libero {

// What changes, from the programs alone (one per role; every robot's instance of `from` is
// edited the same way). Old nodes are named by their child indices from the root.
struct EditPlan {
  struct OldRef {
    std::uint32_t node = 0;   // pre-order index in `from` (checked at the swap: same fingerprint)
    std::uint32_t begin = 0;  // its child indices from the root: steps[begin, begin + length)
    std::uint32_t length = 0;
  };
  // The old node `at` (the root when at.length is 0; otherwise its parent keeps its object)
  // gives its place to the fresh subtree rooted at node `fresh` of the new program.
  struct Replace {
    OldRef at;
    std::uint32_t fresh = 0;
  };
  // In a fresh subtree: child `index` of fresh node `parent` is the old object `old`.
  struct Graft {
    std::uint32_t parent = 0, index = 0;
    OldRef old;
  };
  // A fresh node that takes over the state of its predecessor (Behavior::adoptState).
  struct Adopt {
    std::uint32_t fresh = 0;
    OldRef old;
  };
  std::vector<std::uint32_t> steps;
  std::vector<Replace> replaces;
  std::vector<Graft> grafts;
  std::vector<Adopt> adopts;
  std::vector<OldRef> orphans;  // old leaves no new node keeps: halted if running (pre-order)
  // The grafts (k) and replacements (grafts.size() + k) in the order the swap makes them: by
  // the old node's child indices, last first, so that whatever is done inside an old subtree is
  // done before the subtree itself moves and its old child indices stop leading to it.
  std::vector<std::uint32_t> order;
  // For every node of the new program (pre-order): the old node whose object stands for it,
  // or -1 (a fresh object). Gives the lineage of the edited instance.
  std::vector<std::int32_t> source;
  std::size_t kept = 0;  // new nodes that are old objects
  std::size_t oldNodes = 0, newNodes = 0;
  const Program* to = nullptr;  // the program the edited instance runs
};

// Null when the instances of the programs do not have the pre-order their node tables say.
std::shared_ptr<const EditPlan> planEdit(const Program& from, const Program& to,
                                         const std::vector<std::string>& restartKinds);

// One robot's part, made on the worker: the fresh subtrees of a plan, each made on its own from
// `to` (Program::instantiate(node): the cost of what changed, not of the program), and the fresh
// nodes the grafts and adoptions name.
struct InstanceEdit {
  std::shared_ptr<const EditPlan> plan;
  std::vector<std::unique_ptr<Behavior>> subtrees;  // one per plan->replaces
  std::vector<Behavior*> graftParents;              // one per plan->grafts
  std::vector<Behavior*> adopters;                  // one per plan->adopts
  // The fresh nodes the grafts put out, never ticked (room reserved here: the swap allocates
  // nothing).
  std::vector<std::unique_ptr<Behavior>> unused;
};
std::shared_ptr<InstanceEdit> prepareEdit(std::shared_ptr<const EditPlan> plan, const Program& to);

// What applyEdit reads of the plan (shared by the robots of a role) and of `from`'s node table,
// and what it reads and writes of one robot's edit, for the swap to prefetch (warm.hpp).
void warmPlan(const EditPlan& plan, const Program& from, WarmList& out);
void warmEdit(const InstanceEdit& edit, WarmList& out);

// The lineage of an instance of `from` (with lineage `old`) after `plan`.
std::shared_ptr<const ProgramLineage> editedLineage(const EditPlan& plan,
                                                    const std::shared_ptr<const Program>& from,
                                                    const ProgramLineage& old);

// Applies a prepared edit to `root`, an instance of `from`, and returns the number of nodes
// whose state was carried over. Checks first that every old node the plan names is where it
// says (same fingerprint); nothing changes when one is not. The old nodes it replaced are
// destroyed; the fresh ones it did not use stay in edit.unused.
std::optional<std::size_t> applyEdit(std::unique_ptr<Behavior>& root, InstanceEdit& edit,
                                     const Program& from, TickContext& ctx);

}  // namespace libero
