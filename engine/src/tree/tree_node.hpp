#pragma once
// The base of the built-in behaviour-tree nodes: children taken from the config, and the error
// rule shared by every node. Where BehaviorTree.CPP throws at tick time (a port that cannot be
// read, a threshold larger than the number of children, a skipped condition), a Libero node
// reports the error to the trace sink, halts what it was running and returns FAILURE, so the
// robot keeps going (docs/trees.md, "Run-time errors").
#include <libero/behavior.hpp>
#include <libero/node.hpp>

#include <string>

namespace libero {

class TreeNode : public Behavior {
 public:
  explicit TreeNode(NodeConfig& config) : Behavior(config.info()) {
    setChildren(std::move(config.children()));
  }

 protected:
  // Reports `message`, halts the running children and clears the node's state (its onHalt),
  // and returns FAILURE.
  Status abort(TickContext& ctx, const std::string& message) {
    reportError(ctx, &info(), message);
    return abort(ctx);
  }
  // The same after the error was reported already (by read()).
  Status abort(TickContext& ctx) {
    onHalt(ctx);
    return Status::Failure;
  }
  // The port's value, or null after reporting the read error.
  template <class T>
  const T* read(const Input<T>& port, TickContext& ctx) {
    try {
      return &port.get(ctx);
    } catch (const PortError& e) {
      reportError(ctx, &info(), e.what());
      return nullptr;
    }
  }
};

// A node with exactly one child. tickChild applies BT.CPP's decorator rule: a child that
// finished (SUCCESS/FAILURE) is reset to IDLE right after the decorator's tick.
class Decorator : public TreeNode {
 public:
  using TreeNode::TreeNode;

 protected:
  Behavior& kid() { return child(0); }
  Status tickChild(TickContext& ctx) {
    Status s = kid().tick(ctx);
    if (isCompleted(s)) kid().reset();
    return s;
  }
};

// Timers of Timeout, Delay and Sleep compare the platform clock (TickContext::time, seconds)
// with a deadline; the tolerance absorbs rounding in clocks that add up dt.
inline bool deadlineReached(double now, double deadline) { return now >= deadline - 1e-9; }

// The effective count of a Parallel threshold: negative values count from the number of
// children (-1 = all of them), never below 0.
inline std::int64_t effectiveThreshold(std::int64_t t, std::size_t n) {
  if (t >= 0) return t;
  const std::int64_t e = static_cast<std::int64_t>(n) + t + 1;
  return e < 0 ? 0 : e;
}

}  // namespace libero
