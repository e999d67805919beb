// Sleep (BT.CPP §4.6): RUNNING until msec milliseconds of platform time have passed since it
// started, then SUCCESS (msec="0": SUCCESS at once). A stateful leaf: a halt cancels the wait.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class Sleep final : public Skill {
 public:
  explicit Sleep(NodeConfig& c) : Skill(c), msec_(c.input<std::int64_t>("msec")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Sleep*>(&previous);
    if (!old) return false;
    deadline_ = old->deadline_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onStart(TickContext& ctx) override {
    const std::int64_t msec = msec_.get(ctx);
    if (msec <= 0) return Status::Success;
    deadline_ = ctx.time + static_cast<double>(msec) * 1e-3;
    return Status::Running;
  }
  Status onRunning(TickContext& ctx) override {
    return deadlineReached(ctx.time, deadline_) ? Status::Success : Status::Running;
  }

  Input<std::int64_t> msec_;
  double deadline_ = 0;  // platform time in seconds
};

}  // namespace

NodeKind sleepNode() {
  return kindOf<Sleep>(
      leafManifest("Sleep", NodeCategory::Action, "RUNNING for msec milliseconds, then SUCCESS",
                   {inputPort("msec", ValueType::Int, "milliseconds to wait")}),
      nonNegativeLiterals({"msec"}));
}

}  // namespace libero
