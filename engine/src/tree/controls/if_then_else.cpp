// IfThenElse (BT.CPP §2.8, not reactive): child 0 is the condition, child 1 the "then" branch,
// the optional child 2 the "else" branch. The condition is ticked until it finishes; the chosen
// branch then runs to its end without the condition being checked again.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class IfThenElse final : public TreeNode {
 public:
  using TreeNode::TreeNode;

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<IfThenElse*>(&previous);
    if (!old || old->childCount() != childCount()) return false;
    branch_ = old->branch_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    if (branch_ == 0) {
      switch (child(0).tick(ctx)) {
        case Status::Running: return Status::Running;
        case Status::Success: branch_ = 1; break;
        case Status::Failure:
          if (childCount() < 3) return Status::Failure;  // the condition keeps FAILURE (BT.CPP)
          branch_ = 2;
          break;
        default:
          return abort(ctx,
                       "the condition of IfThenElse was skipped; a condition must succeed or fail");
      }
    }
    const Status s = child(branch_).tick(ctx);
    if (s == Status::Running) return Status::Running;
    haltChildren(ctx);
    branch_ = 0;
    return s;
  }

  void onHalt(TickContext& ctx) override {
    branch_ = 0;
    haltChildren(ctx);
  }

  std::size_t branch_ = 0;  // 0: not chosen yet
};

}  // namespace

NodeKind ifThenElseNode() {
  NodeManifest m = controlManifest(
      "IfThenElse",
      "Ticks the condition (child 1), then runs child 2 if it succeeded or the optional "
      "child 3 if it failed; the condition is not re-checked while a branch runs");
  m.minChildren = 2;
  m.maxChildren = 3;
  return kindOf<IfThenElse>(std::move(m));
}

}  // namespace libero
