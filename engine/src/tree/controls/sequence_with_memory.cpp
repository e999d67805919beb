// SequenceWithMemory (BT.CPP §2.2): a Sequence that remembers where it is. A failure halts only
// the failed child and the ones after it and keeps the index, so the next activation restarts at
// the failed child; a halt keeps the index too, so the sequence resumes at the child that was
// interrupted. Only completing every child starts it over. It always yields after a child that
// succeeded within one tick.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class SequenceWithMemory final : public TreeNode {
 public:
  using TreeNode::TreeNode;

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<SequenceWithMemory*>(&previous);
    if (!old || old->childCount() != childCount()) return false;
    index_ = old->index_;
    skipped_ = old->skipped_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    if (status() == Status::Idle) skipped_ = 0;
    setStatus(Status::Running);
    const std::size_t n = childCount();
    while (index_ < n) {
      Behavior& c = child(index_);
      const Status before = c.status();
      switch (c.tick(ctx)) {
        case Status::Running: return Status::Running;
        case Status::Failure:
          for (std::size_t i = index_; i < n; ++i) haltChild(child(i), ctx);
          return Status::Failure;
        case Status::Skipped:
          ++index_;
          ++skipped_;
          break;
        case Status::Success:
          ++index_;
          if (before == Status::Idle && index_ < n) {
            ctx.requestWakeUp();
            return Status::Running;
          }
          break;
        case Status::Idle: break;
      }
    }
    const bool allSkipped = skipped_ == n;
    haltChildren(ctx);
    index_ = 0;
    skipped_ = 0;
    return allSkipped ? Status::Skipped : Status::Success;
  }

  // The index survives a halt (BT.CPP's behaviour, kept on purpose: docs/trees.md).
  void onHalt(TickContext& ctx) override {
    skipped_ = 0;
    haltChildren(ctx);
  }

  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace

NodeKind sequenceWithMemoryNode() {
  return kindOf<SequenceWithMemory>(
      controlManifest("SequenceWithMemory",
                      "Sequence that keeps its place across failures and halts: it restarts at the "
                      "failed or interrupted child"));
}

}  // namespace libero
