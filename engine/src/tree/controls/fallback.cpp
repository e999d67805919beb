// Fallback and AsyncFallback (BT.CPP §2.3): tick children in order, resuming at the running
// child; the first success halts the others and succeeds; all failed (not all skipped) fails.
// AsyncFallback also yields after a child that failed within one tick.
#include "tree/controls/ordered.hpp"
#include "tree/nodes.hpp"

namespace libero {

NodeKind fallbackNode() {
  return kindOf<OrderedControl<Status::Failure, false>>(controlManifest(
      "Fallback",
      "Tries children in order, resuming at the running one; succeeds at the first success"));
}

NodeKind asyncFallbackNode() {
  return kindOf<OrderedControl<Status::Failure, true>>(controlManifest(
      "AsyncFallback",
      "Fallback that yields (returns RUNNING and asks for an immediate re-tick) after each child "
      "that failed within one tick"));
}

}  // namespace libero
