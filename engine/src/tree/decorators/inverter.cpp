// Inverter (BT.CPP §3): SUCCESS becomes FAILURE and FAILURE becomes SUCCESS; RUNNING and
// SKIPPED pass through.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class Inverter final : public Decorator {
 public:
  using Decorator::Decorator;

 private:
  Status onTick(TickContext& ctx) override {
    setStatus(Status::Running);
    const Status s = tickChild(ctx);
    if (s == Status::Success) return Status::Failure;
    if (s == Status::Failure) return Status::Success;
    return s;
  }
};

}  // namespace

NodeKind inverterNode() {
  return kindOf<Inverter>(decoratorManifest("Inverter", "Swaps the child's SUCCESS and FAILURE"));
}

}  // namespace libero
