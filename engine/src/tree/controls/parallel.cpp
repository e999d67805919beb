// Parallel (BT.CPP §2.6): ticks every child that has not finished in this activation, and
// decides as soon as success_count children succeeded (SUCCESS) or success became impossible or
// failure_count children failed (FAILURE); the deciding check runs after every child, so later
// children are not ticked in the deciding tick, and the running ones are halted. Negative
// thresholds count from the number of children (-1 = all). Both are read on every tick.
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

#include <vector>

namespace libero {

namespace {

class Parallel final : public TreeNode {
 public:
  explicit Parallel(NodeConfig& c)
      : TreeNode(c),
        successCount_(c.input<std::int64_t>("success_count")),
        failureCount_(c.input<std::int64_t>("failure_count")),
        done_(childCount(), 0) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<Parallel*>(&previous);
    if (!old || old->done_.size() != done_.size()) return false;
    done_ = old->done_;
    succeeded_ = old->succeeded_;
    failed_ = old->failed_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    const std::int64_t* successCount = read(successCount_, ctx);
    const std::int64_t* failureCount = read(failureCount_, ctx);
    if (!successCount || !failureCount) return abort(ctx);
    const std::size_t n = childCount();
    const std::int64_t needSuccess = effectiveThreshold(*successCount, n);
    const std::int64_t needFailure = effectiveThreshold(*failureCount, n);
    const auto count = static_cast<std::int64_t>(n);
    if (count < needSuccess || count < needFailure)
      return abort(ctx, "Parallel needs " + std::to_string(std::max(needSuccess, needFailure)) +
                            " children for its thresholds but has " + std::to_string(n));
    setStatus(Status::Running);
    std::int64_t skippedNow = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done_[i]) {
        switch (child(i).tick(ctx)) {
          case Status::Success: done_[i] = 1, ++succeeded_; break;
          case Status::Failure: done_[i] = 1, ++failed_; break;
          case Status::Skipped: ++skippedNow; break;  // not done: ticked again next time
          default: break;
        }
      }
      const bool succeeded = succeeded_ >= needSuccess ||
                             (*successCount < 0 && succeeded_ + skippedNow >= needSuccess);
      if (succeeded) return finish(ctx, Status::Success);
      if (count - failed_ < needSuccess || failed_ == needFailure)
        return finish(ctx, Status::Failure);
    }
    return skippedNow == count ? Status::Skipped : Status::Running;
  }

  Status finish(TickContext& ctx, Status result) {
    onHalt(ctx);
    return result;
  }

  void onHalt(TickContext& ctx) override {
    std::fill(done_.begin(), done_.end(), 0);
    succeeded_ = failed_ = 0;
    haltChildren(ctx);
  }

  Input<std::int64_t> successCount_;
  Input<std::int64_t> failureCount_;
  std::vector<char> done_;  // children finished in this activation
  std::int64_t succeeded_ = 0;
  std::int64_t failed_ = 0;
};

// Literal thresholds larger than the number of children can never be met: a load error here
// (BT.CPP throws on the first tick).
void checkThresholds(const NodeDef& def, std::span<const PortBinding> ports, Diagnostics& diag) {
  const std::size_t n = def.children.size();
  for (const char* name : {"success_count", "failure_count"}) {
    const std::int64_t* v = intLiteral(ports, name);
    if (v && effectiveThreshold(*v, n) > static_cast<std::int64_t>(n))
      diag.error(portLocation(def, name),
                 std::string(name) + "=\"" + std::to_string(*v) +
                     "\" needs more children than the " + std::to_string(n) + " this Parallel has",
                 "use a value from " + std::to_string(-static_cast<std::int64_t>(n) - 1) + " to " +
                     std::to_string(n));
  }
}

}  // namespace

NodeKind parallelNode() {
  return kindOf<Parallel>(
      controlManifest(
          "Parallel",
          "Ticks all children; succeeds when success_count of them succeeded, fails when "
          "failure_count "
          "failed or success became impossible",
          {inputPort(
               "success_count", ValueType::Int,
               "children that must succeed; negative counts from the number of children (-1: all)",
               "-1"),
           inputPort(
               "failure_count", ValueType::Int,
               "children whose failure fails the node; negative counts from the number of children",
               "1")}),
      checkThresholds);
}

}  // namespace libero
