#pragma once
#include <libero/behavior.hpp>

namespace libero {

// Hot reload's matching rule (docs/reload.md): a node of the new instance takes over the
// runtime state of the old node with the same path when both have the same kind and the same
// fingerprint (its own definition and its children's identities). Old running nodes that find
// no match are halted. Returns how many nodes kept their state.
std::size_t adoptUnchanged(Behavior& oldRoot, Behavior& newRoot, TickContext& ctx);

}  // namespace libero
