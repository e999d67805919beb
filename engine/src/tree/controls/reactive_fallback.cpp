// ReactiveFallback (BT.CPP §2.5): re-tries every earlier child on each tick; the running child
// is halted as soon as an earlier one succeeds or starts running itself.
#include "tree/controls/reactive.hpp"
#include "tree/nodes.hpp"

namespace libero {

NodeKind reactiveFallbackNode() {
  return kindOf<ReactiveControl<Status::Failure>>(
      controlManifest("ReactiveFallback",
                      "Fallback that re-tries earlier children every tick and halts the running "
                      "child when one of them succeeds"));
}

}  // namespace libero
