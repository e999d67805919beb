// RetryUntilSuccessful (BT.CPP §3): runs the child again after each failure, up to num_attempts
// times (-1: forever), and succeeds at its first success. After a child that failed within one
// tick it yields (RUNNING plus a wake-up) before the next attempt. num_attempts is re-read
// every tick and after every failure.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

namespace libero {

namespace {

class RetryUntilSuccessful final : public Decorator {
 public:
  explicit RetryUntilSuccessful(NodeConfig& c)
      : Decorator(c), attempts_(c.input<std::int64_t>("num_attempts")) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<RetryUntilSuccessful*>(&previous);
    if (!old) return false;
    tries_ = old->tries_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    const std::int64_t* attempts = read(attempts_, ctx);
    if (!attempts) return abort(ctx);
    std::int64_t n = *attempts;
    bool more = tries_ < n || n == -1;
    setStatus(Status::Running);
    while (more) {
      const Status before = kid().status();
      switch (kid().tick(ctx)) {
        case Status::Success:
          tries_ = 0;
          kid().reset();
          return Status::Success;
        case Status::Failure: {
          ++tries_;
          kid().reset();
          attempts = read(attempts_, ctx);
          if (!attempts) return abort(ctx);
          n = *attempts;
          more = tries_ < n || n == -1;
          if (more && before == Status::Idle) {
            ctx.requestWakeUp();
            return Status::Running;
          }
          break;
        }
        case Status::Skipped: kid().reset(); return Status::Skipped;
        default: return Status::Running;
      }
    }
    tries_ = 0;
    return Status::Failure;
  }

  void onHalt(TickContext& ctx) override {
    tries_ = 0;
    haltChildren(ctx);
  }

  Input<std::int64_t> attempts_;
  std::int64_t tries_ = 0;
};

}  // namespace

NodeKind retryUntilSuccessfulNode() {
  return kindOf<RetryUntilSuccessful>(decoratorManifest(
      "RetryUntilSuccessful", "Runs the child again after each failure, up to num_attempts times",
      {inputPort("num_attempts", ValueType::Int, "how many attempts; -1 retries forever")}));
}

}  // namespace libero
