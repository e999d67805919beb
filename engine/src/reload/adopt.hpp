#pragma once
#include <libero/behavior.hpp>
#include <libero/program.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libero {

// Hot reload's matching rule (docs/reload.md): a node of the new instance takes over the
// runtime state of the old node with the same path when both have the same kind and the same
// fingerprint (its own definition). Inner nodes take over their status and control state
// (adoptState); a matching leaf (a skill, a condition) is itself moved from the old instance
// into the new one, so its C++ state (timers, targets, a running motion) carries over and its
// onStart is not called again. Old running nodes that find no match are halted, deepest first.
// Nodes of `restartKinds` (skills whose code was reloaded) never match.
struct AdoptResult {
  std::size_t kept = 0;   // nodes whose state was carried over (moved leaves included)
  std::size_t moved = 0;  // leaves moved from the old instance (they point into the old Program)
};
// The same decision made from the programs alone (on the reloader's worker): for every node of
// `fresh` in pre-order, the index (pre-order) of the node of `old` it takes over, or -1.
std::vector<std::int32_t> planAdoption(const Program& old, const Program& fresh,
                                       const std::vector<std::string>& restartKinds);

// The rule applied to a running instance and a fresh instance of the new program, matched by
// path (when no edit was prepared: reload/edit.hpp): the old leaves the new instance keeps are
// moved into it, the caller destroys the old instance.
AdoptResult adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx,
                           const std::vector<std::string>& restartKinds = {});

}  // namespace libero
