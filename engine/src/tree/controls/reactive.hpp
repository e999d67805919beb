#pragma once
// The shared logic of ReactiveSequence and ReactiveFallback (BT.CPP §2.4, §2.5): every tick
// starts again at child 0, so earlier children (conditions) are re-checked while a later child
// runs. `Continue` is the result that moves on (SUCCESS for the sequence, FAILURE for the
// fallback). A RUNNING child halts every other child; the stopping result halts a later running
// child and ends the node.
#include "tree/tree_node.hpp"

namespace libero {

template <Status Continue>
class ReactiveControl final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 private:
  static constexpr Status kStop = Continue == Status::Success ? Status::Failure : Status::Success;

  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const std::size_t n = childCount();
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Status s = child(i).tick(ctx);
      if (s == Status::Running) {
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) haltChild(child(j), ctx);
        return Status::Running;
      }
      if (s == kStop) {
        haltChildren(ctx);
        return kStop;
      }
      if (s == Status::Skipped) {
        haltChild(child(i), ctx);  // also halts a skipped-but-RUNNING control
        ++skipped;
      }
    }
    haltChildren(ctx);
    return skipped == n ? Status::Skipped : Continue;
  }
};

}  // namespace libero
