// Timeout (BT.CPP §3): fails when the child has not finished msec milliseconds after the
// activation started. Libero is single-threaded, so the rule is: at the first tick at or after
// the deadline, the running child is halted and the node returns FAILURE without ticking it.
// msec="0" means no timeout.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

#include <limits>

namespace libero {

namespace {

class Timeout final : public Decorator {
 public:
  explicit Timeout(NodeConfig& c) : Decorator(c), msec_(c.input<std::int64_t>("msec")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Timeout*>(&previous);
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
      deadline_ = *msec > 0 ? ctx.time + static_cast<double>(*msec) * 1e-3
                            : std::numeric_limits<double>::infinity();
      setStatus(Status::Running);
    }
    if (deadlineReached(ctx.time, deadline_)) {
      haltChild(kid(), ctx);
      started_ = false;
      return Status::Failure;
    }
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

NodeKind timeoutNode() {
  return kindOf<Timeout>(
      decoratorManifest(
          "Timeout", "Halts the child and fails when it has not finished within msec milliseconds",
          {inputPort("msec", ValueType::Int, "milliseconds; 0 means no timeout")}),
      nonNegativeLiterals({"msec"}));
}

}  // namespace libero
