// AlwaysFailure (BT.CPP §4.1).
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class AlwaysFailure final : public TreeNode {
 public:
  using TreeNode::TreeNode;

 private:
  Status onTick(TickContext&) override { return Status::Failure; }
};

}  // namespace

NodeKind alwaysFailureNode() {
  return kindOf<AlwaysFailure>(
      leafManifest("AlwaysFailure", NodeCategory::Action, "Returns FAILURE"));
}

}  // namespace libero
