// Sequence and AsyncSequence (BT.CPP §2.1): tick children in order, resuming at the running
// child; the first failure halts the others and fails; all succeeded (not all skipped) succeeds.
// AsyncSequence also yields after a child that succeeded within one tick.
#include "tree/controls/ordered.hpp"
#include "tree/nodes.hpp"

namespace libero {

NodeKind sequenceNode() {
  return kindOf<OrderedControl<Status::Success, false>>(controlManifest(
      "Sequence",
      "Ticks children in order, resuming at the running one; fails at the first failure"));
}

NodeKind asyncSequenceNode() {
  return kindOf<OrderedControl<Status::Success, true>>(controlManifest(
      "AsyncSequence",
      "Sequence that yields (returns RUNNING and asks for an immediate re-tick) after each child "
      "that succeeded within one tick"));
}

}  // namespace libero
