#pragma once
// The shared logic of Sequence, AsyncSequence, Fallback and AsyncFallback (BT.CPP §2.1, §2.3):
// tick the children in order, resuming at the running one; `Continue` is the result that moves
// on to the next child (SUCCESS for sequences, FAILURE for fallbacks), the other result ends the
// node. Skipped children are stepped over; if every child was skipped the node is SKIPPED.
#include "tree/tree_node.hpp"

namespace libero {

template <Status Continue, bool Async>
class OrderedControl final : public TreeNode {
 public:
  using TreeNode::TreeNode;

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<OrderedControl*>(&previous);
    if (!old || old->childCount() != childCount()) return false;
    index_ = old->index_;
    skipped_ = old->skipped_;
    return Behavior::adoptState(previous);
  }

 private:
  static constexpr Status kStop = Continue == Status::Success ? Status::Failure : Status::Success;

  Status onTick(TickContext& ctx) override {
    if (status() == Status::Idle) skipped_ = 0;
    setStatus(Status::Running);
    const std::size_t n = childCount();
    while (index_ < n) {
      Behavior& c = child(index_);
      const Status before = c.status();
      const Status s = c.tick(ctx);
      if (s == Continue) {
        ++index_;
        // Yield (AsyncSequence/AsyncFallback): a child that finished synchronously hands the
        // tick back to the driver, so reactive ancestors re-check their conditions first.
        if constexpr (Async) {
          if (before == Status::Idle && index_ < n) {
            ctx.requestWakeUp();
            return Status::Running;
          }
        }
      } else if (s == Status::Skipped) {
        ++index_;
        ++skipped_;
      } else if (s == kStop) {
        haltChildren(ctx);
        index_ = 0;
        return kStop;
      } else {
        return Status::Running;
      }
    }
    const bool allSkipped = skipped_ == n;
    haltChildren(ctx);
    index_ = 0;
    skipped_ = 0;
    return allSkipped ? Status::Skipped : Continue;
  }

  void onHalt(TickContext& ctx) override {
    index_ = 0;
    skipped_ = 0;
    haltChildren(ctx);
  }

  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace libero
