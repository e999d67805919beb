// ForceSuccess (BT.CPP §3): a finished child gives SUCCESS; RUNNING and SKIPPED pass through.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class ForceSuccess final : public Decorator {
 public:
  using Decorator::Decorator;

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const Status s = tickChild(ctx);
    return isCompleted(s) ? Status::Success : s;
  }
};

}  // namespace

NodeKind forceSuccessNode() {
  return kindOf<ForceSuccess>(
      decoratorManifest("ForceSuccess", "Succeeds whenever the child finishes"));
}

}  // namespace libero
