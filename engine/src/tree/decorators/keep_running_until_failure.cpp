// KeepRunningUntilFailure (BT.CPP §3): RUNNING while the child succeeds (it is started again on
// the next tick, without a yield), FAILURE when it fails. A skipped child also gives RUNNING.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class KeepRunningUntilFailure final : public Decorator {
 public:
  using Decorator::Decorator;

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const Status s = tickChild(ctx);
    return s == Status::Failure ? Status::Failure : Status::Running;
  }
};

}  // namespace

NodeKind keepRunningUntilFailureNode() {
  return kindOf<KeepRunningUntilFailure>(decoratorManifest(
      "KeepRunningUntilFailure", "Runs the child again after every success; fails when it fails"));
}

}  // namespace libero
