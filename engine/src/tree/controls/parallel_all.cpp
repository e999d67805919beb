// ParallelAll (BT.CPP §2.7): ticks every child until all of them have finished (no early exit),
// then fails if at least max_failures of them failed, else succeeds. A negative max_failures
// counts from the number of children; max_failures="0" always fails (as in BT.CPP).
#include "tree/nodes.hpp"
#include "tree/tree_node.hpp"

#include <vector>

namespace libero {

namespace {

class ParallelAll final : public TreeNode {
 public:
  explicit ParallelAll(NodeConfig& c)
      : TreeNode(c), maxFailures_(c.input<std::int64_t>("max_failures")), done_(childCount(), 0) {}

  bool adoptState(Behavior& previous) override {
    auto* old = dynamic_cast<ParallelAll*>(&previous);
    if (!old || old->done_.size() != done_.size()) return false;
    done_ = old->done_;
    finished_ = old->finished_;
    failed_ = old->failed_;
    return Behavior::adoptState(previous);
  }

 private:
  Status onTick(TickContext& ctx) override {
    const std::int64_t* maxFailures = read(maxFailures_, ctx);
    if (!maxFailures) return abort(ctx);
    const std::size_t n = childCount();
    const std::int64_t threshold = effectiveThreshold(*maxFailures, n);
    if (static_cast<std::int64_t>(n) < threshold)
      return abort(ctx, "ParallelAll: max_failures needs " + std::to_string(threshold) +
                            " children but has " + std::to_string(n));
    setStatus(Status::Running);
    std::size_t skippedNow = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (done_[i]) continue;
      switch (child(i).tick(ctx)) {
        case Status::Success: done_[i] = 1, ++finished_; break;
        case Status::Failure: done_[i] = 1, ++finished_, ++failed_; break;
        case Status::Skipped: ++skippedNow; break;
        default: break;
      }
    }
    if (skippedNow == n) return Status::Skipped;
    if (skippedNow + finished_ >= n) {
      const Status result = failed_ >= threshold ? Status::Failure : Status::Success;
      onHalt(ctx);
      return result;
    }
    return Status::Running;
  }

  void onHalt(TickContext& ctx) override {
    std::fill(done_.begin(), done_.end(), 0);
    finished_ = 0;
    failed_ = 0;
    haltChildren(ctx);
  }

  Input<std::int64_t> maxFailures_;
  std::vector<char> done_;
  std::size_t finished_ = 0;
  std::int64_t failed_ = 0;
};

void checkMaxFailures(const NodeDef& def, std::span<const PortBinding> ports, Diagnostics& diag) {
  const std::size_t n = def.children.size();
  const std::int64_t* v = intLiteral(ports, "max_failures");
  if (v && effectiveThreshold(*v, n) > static_cast<std::int64_t>(n))
    diag.error(portLocation(def, "max_failures"), "max_failures=\"" + std::to_string(*v) +
                                                      "\" needs more children than the " +
                                                      std::to_string(n) + " this ParallelAll has");
}

}  // namespace

NodeKind parallelAllNode() {
  return kindOf<ParallelAll>(
      controlManifest(
          "ParallelAll",
          "Ticks all children until every one has finished; fails if at least max_failures failed",
          {inputPort("max_failures", ValueType::Int,
                     "failures that fail the node; negative counts from the number of children",
                     "1")}),
      checkMaxFailures);
}

}  // namespace libero
