// Delay (BT.CPP §3): at the start of an activation, waits delay_msec milliseconds (returning
// RUNNING, at least for one tick even with 0), then ticks the child on every tick and returns
// its status. The wait restarts after the child finishes or the node is halted.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class Delay final : public Decorator {
 public:
  explicit Delay(NodeConfig& c) : Decorator(c), msec_(c.input<std::int64_t>("delay_msec")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Delay*>(&previous);
    if (!old) return false;
    started_ = old->started_;
    deadline_ = old->deadline_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    if (!started_) {
      const std::int64_t* msec = read(msec_, ctx);
      if (!msec) return abort(ctx);
      started_ = true;
      deadline_ = ctx.time + static_cast<double>(*msec) * 1e-3;
      setStatus(Status::Running);
      return Status::Running;
    }
    if (!deadlineReached(ctx.time, deadline_)) return Status::Running;
    const Status s = tickChild(ctx);
    if (isCompleted(s)) started_ = false;
    return s;
  }

  void onHalt(TickContext& ctx) override {
    started_ = false;
    haltChildren(ctx);
  }

  Input<std::int64_t> msec_;
  bool started_ = false;
  double deadline_ = 0;  // platform time in seconds
};

}  // namespace

NodeKind delayNode() {
  return kindOf<Delay>(
      decoratorManifest(
          "Delay", "Waits delay_msec milliseconds before ticking the child",
          {inputPort("delay_msec", ValueType::Int, "milliseconds to wait at each activation")}),
      nonNegativeLiterals({"delay_msec"}));
}

}  // namespace libero
