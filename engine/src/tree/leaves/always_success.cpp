// AlwaysSuccess (BT.CPP §4.1).
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class AlwaysSuccess final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 private:
  Status onTick(TickContext&) override { return Status::Success; }
};

}  // namespace

NodeKind alwaysSuccessNode() {
  return kindOf<AlwaysSuccess>(
      leafManifest("AlwaysSuccess", NodeCategory::Action, "Returns SUCCESS"));
}

}  // namespace libero
