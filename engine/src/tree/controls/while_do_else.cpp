// WhileDoElse (BT.CPP §2.9, reactive if/else): the condition (child 0) is ticked on every tick;
// while it succeeds child 1 runs, while it fails the optional child 2 runs, and switching halts
// the branch that was running.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class WhileDoElse final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const bool hasElse = childCount() == 3;
    Status s = Status::Failure;
    switch (child(0).tick(ctx)) {
      case Status::Running: return Status::Running;
      case Status::Success:
        if (hasElse) haltChild(child(2), ctx);
        s = child(1).tick(ctx);
        break;
      case Status::Failure:
        if (hasElse) {
          haltChild(child(1), ctx);
          s = child(2).tick(ctx);
        }
        break;
      default:
        return abort(ctx,
                     "the condition of WhileDoElse was skipped; a condition must succeed or fail");
    }
    if (s == Status::Running) return Status::Running;
    haltChildren(ctx);
    return s;
  }
};

}  // namespace

NodeKind whileDoElseNode() {
  NodeManifest m = controlManifest(
      "WhileDoElse",
      "Re-checks the condition (child 1) every tick: runs child 2 while it succeeds, the "
      "optional child 3 while it fails, halting the other branch");
  m.minChildren = 2;
  m.maxChildren = 3;
  return kindOf<WhileDoElse>(std::move(m));
}

}  // namespace libero
