// RunOnce (BT.CPP §3): ticks the child until it has finished once; from then on the child is
// never ticked again and the node returns SKIPPED (then_skip="true", the default) or the child's
// remembered result. The memory lasts as long as the instance: halts do not clear it.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class RunOnce final : public Decorator {
 public:
  explicit RunOnce(NodeConfig& c) : Decorator(c), thenSkip_(c.input<bool>("then_skip")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<RunOnce*>(&previous);
    if (!old) return false;
    done_ = old->done_;
    result_ = old->result_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    const bool* thenSkip = read(thenSkip_, ctx);
    if (!thenSkip) return abort(ctx);
    if (done_) return *thenSkip ? Status::Skipped : result_;
    setStatus(Status::Running);
    const Status s = tickChild(ctx);
    if (isCompleted(s)) {
      done_ = true;
      result_ = s;
    }
    return s;
  }

  Input<bool> thenSkip_;
  bool done_ = false;  // survives halts (BT.CPP's behaviour, kept on purpose)
  Status result_ = Status::Idle;
};

}  // namespace

NodeKind runOnceNode() {
  return kindOf<RunOnce>(decoratorManifest(
      "RunOnce",
      "Runs the child to its end once; afterwards returns SKIPPED or the remembered result",
      {inputPort("then_skip", ValueType::Bool,
                 "after the first run: true returns SKIPPED, false the result", "true")}));
}

}  // namespace libero
