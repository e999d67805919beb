// ForceFailure (BT.CPP §3): a finished child gives FAILURE; RUNNING and SKIPPED pass through.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class ForceFailure final : public Decorator {
 public:
  using Decorator::Decorator;

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const Status s = tickChild(ctx);
    return isCompleted(s) ? Status::Failure : s;
  }
};

}  // namespace

NodeKind forceFailureNode() {
  return kindOf<ForceFailure>(
      decoratorManifest("ForceFailure", "Fails whenever the child finishes"));
}

}  // namespace libero
