#pragma once
#include <libero/behavior.hpp>

namespace libero {

// Hot reload's matching rule (docs/reload.md): a node of the new instance takes over the
// runtime state of the old node with the same path when both have the same kind and the same
// fingerprint (its own definition). Inner nodes take over their status and control state
// (adoptState); a matching leaf (a skill, a condition) is itself moved from the old instance
// into the new one, so its C++ state (timers, targets, a running motion) carries over and its
// onStart is not called again. Old running nodes that find no match are halted, deepest first.
struct AdoptResult {
  std::size_t kept = 0;   // nodes whose state was carried over (moved leaves included)
  std::size_t moved = 0;  // leaves moved from the old instance (they point into the old Program)
};
AdoptResult adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx);

}  // namespace libero
