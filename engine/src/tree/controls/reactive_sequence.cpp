// ReactiveSequence (BT.CPP §2.4): re-checks every earlier child on each tick; the running child
// is halted as soon as an earlier one fails or starts running itself.
#include "tree/controls/reactive.hpp"
#include "tree/nodes.hpp"

namespace libero {

namespace {

// BT.CPP's "one asynchronous child" load rule: at most one direct AsyncSequence child.
void checkOneAsyncChild(const NodeDef& def, std::span<const PortBinding>, Diagnostics& diag) {
  const NodeDef* first = nullptr;
  for (const auto& c : def.children) {
    const bool async = c.tag == "AsyncSequence" ||
                       ((c.tag == "Control") && c.attributeOr("ID") == "AsyncSequence");
    if (!async) continue;
    if (!first) {
      first = &c;
      continue;
    }
    diag.error(c.where, "a ReactiveSequence may have only one AsyncSequence child",
               "the first one is at " + first->where.str());
  }
}

}  // namespace

NodeKind reactiveSequenceNode() {
  return kindOf<ReactiveControl<Status::Success>>(
      controlManifest("ReactiveSequence",
                      "Sequence that re-checks earlier children every tick and halts the running "
                      "child when one "
                      "of them fails"),
      checkOneAsyncChild);
}

}  // namespace libero
