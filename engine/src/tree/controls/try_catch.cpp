// TryCatch (BT.CPP §2.11): children 1..N-1 are the try block, run like a Sequence; when one of
// them fails, the last child (the catch block) runs to its end and the node then FAILS whatever
// the catch block returned. With catch_on_halt="true", halting the node during the try block
// also runs the catch block once (and halts it if it is still running).
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class TryCatch final : public TreeNode {
 public:
  explicit TryCatch(NodeConfig& c) : TreeNode(c), catchOnHalt_(c.input<bool>("catch_on_halt")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<TryCatch*>(&previous);
    if (!old || old->childCount() != childCount()) return false;
    index_ = old->index_;
    skipped_ = old->skipped_;
    catching_ = old->catching_;
    return Behavior::adoptState(previous);
  }

 private:
  Behavior& catchBlock() { return child(childCount() - 1); }

  Status onTick(TickContext& ctx) override {
    if (status() == Status::Idle) {
      skipped_ = 0;
      catching_ = false;
    }
    setStatus(Status::Running);
    if (catching_) return runCatch(ctx);
    const std::size_t tries = childCount() - 1;
    while (index_ < tries) {
      switch (child(index_).tick(ctx)) {
        case Status::Running: return Status::Running;
        case Status::Failure:
          haltChildren(ctx);
          index_ = 0;
          catching_ = true;
          return runCatch(ctx);
        case Status::Skipped: ++skipped_; [[fallthrough]];
        case Status::Success: ++index_; break;
        case Status::Idle: break;
      }
    }
    const bool allSkipped = skipped_ == tries;
    haltChildren(ctx);
    index_ = 0;
    skipped_ = 0;
    return allSkipped ? Status::Skipped : Status::Success;
  }

  Status runCatch(TickContext& ctx) {
    if (catchBlock().tick(ctx) == Status::Running) return Status::Running;
    haltChildren(ctx);
    catching_ = false;
    return Status::Failure;
  }

  void onHalt(TickContext& ctx) override {
    bool runCatchBlock = false;
    if (isActive(status()) && !catching_) {
      try {
        runCatchBlock = catchOnHalt_.get(ctx);
      } catch (const PortError& e) {
        reportError(ctx, &info(), e.what());
      }
    }
    if (runCatchBlock) {
      for (std::size_t i = 0; i + 1 < childCount(); ++i) haltChild(child(i), ctx);
      if (catchBlock().tick(ctx) == Status::Running) haltChild(catchBlock(), ctx);
    }
    haltChildren(ctx);
    index_ = 0;
    skipped_ = 0;
    catching_ = false;
  }

  Input<bool> catchOnHalt_;
  std::size_t index_ = 0;
  std::size_t skipped_ = 0;
  bool catching_ = false;
};

}  // namespace

NodeKind tryCatchNode() {
  NodeManifest m =
      controlManifest("TryCatch",
                      "Runs children 1..N-1 as a sequence; if one fails, runs the last child (the "
                      "catch block) and fails",
                      {inputPort("catch_on_halt", ValueType::Bool,
                                 "also run the catch block when the node is halted", "false")});
  m.minChildren = 2;
  return kindOf<TryCatch>(std::move(m));
}

}  // namespace libero
