// Repeat (BT.CPP §3): runs the child num_cycles times (-1: forever) and succeeds; a failure
// fails at once. After a child that succeeded within one tick it yields (RUNNING plus a
// wake-up) before the next cycle; a child that ran over several ticks is restarted in the same
// tick. num_cycles is re-read every tick.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class Repeat final : public Decorator {
 public:
  explicit Repeat(NodeConfig& c) : Decorator(c), cycles_(c.input<std::int64_t>("num_cycles")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Repeat*>(&previous);
    if (!old) return false;
    count_ = old->count_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    const std::int64_t* cycles = read(cycles_, ctx);
    if (!cycles) return abort(ctx);
    const std::int64_t n = *cycles;
    bool more = count_ < n || n == -1;
    setStatus(Status::Running);
    while (more) {
      const Status before = kid().status();
      switch (kid().tick(ctx)) {
        case Status::Success:
          ++count_;
          more = count_ < n || n == -1;
          kid().reset();
          if (more && before == Status::Idle) {
            ctx.requestWakeUp();
            return Status::Running;
          }
          break;
        case Status::Failure:
          count_ = 0;
          kid().reset();
          return Status::Failure;
        case Status::Skipped: kid().reset(); return Status::Skipped;
        default: return Status::Running;
      }
    }
    count_ = 0;
    return Status::Success;
  }

  void onHalt(TickContext& ctx) override {
    count_ = 0;
    haltChildren(ctx);
  }

  Input<std::int64_t> cycles_;
  std::int64_t count_ = 0;
};

}  // namespace

NodeKind repeatNode() {
  return kindOf<Repeat>(
      decoratorManifest("Repeat", "Runs the child num_cycles times while it succeeds",
                        {inputPort("num_cycles", ValueType::Int,
                                   "how many successes to repeat; -1 repeats forever")}));
}

}  // namespace libero
