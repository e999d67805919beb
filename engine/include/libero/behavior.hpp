#pragma once
#include <libero/context.hpp>
#include <libero/node.hpp>
#include <libero/status.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace libero {

// Everything that runs is a Behavior: skills, tree nodes, state-machine options, arbitrators.
// tick() is the BehaviorTree.CPP v4 tick wrapper (pre-conditions, the node's own logic,
// post-conditions, storing the status); halt() stops the node and resets its state.
// Runtime state lives in these objects, which make up one robot's Instance of a Program;
// the Program's NodeInfo they point to is shared and immutable.
class Behavior {
 public:
  explicit Behavior(const NodeInfo& info) : info_(&info) {}
  virtual ~Behavior() = default;
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;

  Status tick(TickContext& ctx);
  // Runs the node's halt logic (halting running children), sets IDLE, then runs _onHalted.
  void halt(TickContext& ctx);
  // Sets IDLE without callbacks or scripts (BT.CPP's reset).
  void reset() { status_ = Status::Idle; }

  Status status() const { return status_; }
  const NodeInfo& info() const { return *info_; }
  std::span<const std::unique_ptr<Behavior>> children() const {
    return {children_.get(), childCount_};
  }
  void setHooks(const NodeHooks* hooks) { hooks_ = hooks; }
  const NodeHooks* hooks() const { return hooks_; }

  // Hot reload: take over the runtime state of the node this one replaces (same kind, same
  // definition, same position). Children are adopted separately. Returns false when the state
  // cannot be carried over (the node then starts fresh).
  virtual bool adoptState(Behavior& previous) {
    status_ = previous.status_;
    return true;
  }

  // Hot reload: exchanges this node's child `i` with `other`'s child `j` (a leaf whose state
  // must survive a reload moves into the new instance this way). Both parents are told.
  void swapChild(std::size_t i, Behavior& other, std::size_t j) {
    Behavior& mine = *children_[i];
    Behavior& theirs = *other.children_[j];
    std::swap(children_[i], other.children_[j]);
    onChildReplaced(mine, theirs);
    other.onChildReplaced(theirs, mine);
  }

  // Hot reload (engine/src/reload/edit.cpp): puts `next` in place of child `i` and returns the
  // child it replaces; the node is told (onChildReplaced).
  std::unique_ptr<Behavior> replaceChild(std::size_t i, std::unique_ptr<Behavior> next) {
    std::unique_ptr<Behavior> before = std::exchange(children_[i], std::move(next));
    onChildReplaced(*before, *children_[i]);
    return before;
  }
  // Hot reload: takes child `i` out and leaves its place empty. Only for a node that is
  // destroyed afterwards without being ticked or halted again.
  std::unique_ptr<Behavior> releaseChild(std::size_t i) { return std::move(children_[i]); }
  // Hot reload: whether an object of this kind, made from an element with the same kind and
  // fingerprint, may stay in the running instance in place of a fresh one: true when the object
  // is made from its own element alone, so that its state is all it adds. False for nodes made
  // from a definition the fingerprint does not cover (a state machine, an arbitrator) and for
  // nodes that cache their children without onChildReplaced.
  virtual bool reusableOnReload() const { return true; }

  // Short text for traces and `libero tick` (a state machine's state, an arbitrator's
  // intention); empty for most nodes.
  virtual std::string detail() const { return {}; }

 protected:
  virtual Status onTick(TickContext& ctx) = 0;
  // Halt logic of this node; called by halt() while the status is still the old one.
  virtual void onHalt(TickContext& ctx) { haltChildren(ctx); }
  // A child object was exchanged (swapChild): nodes that cache child pointers update them.
  virtual void onChildReplaced(Behavior& before, Behavior& after) {
    (void)before;
    (void)after;
  }

  // BT.CPP's haltChild: halt a RUNNING child, then reset it.
  static void haltChild(Behavior& child, TickContext& ctx) {
    if (child.status_ == Status::Running)
      child.halt(ctx);
    else
      child.status_ = Status::Idle;
  }
  // haltChild on every child in index order (BT.CPP's resetAll).
  void haltChildren(TickContext& ctx) {
    for (std::uint32_t i = 0; i < childCount_; ++i) haltChild(*children_[i], ctx);
  }
  void setStatus(Status s) { status_ = s; }
  Behavior& child(std::size_t i) { return *children_[i]; }
  std::size_t childCount() const { return childCount_; }
  // Takes the children over (once, from the constructor of a node kind that has any).
  void setChildren(std::vector<std::unique_ptr<Behavior>> children);

 private:
  Status tickHooked(TickContext& ctx);
  // A fixed array, not a vector: the children never change in number after construction (a
  // reload exchanges them one for one), and the vector's 24 bytes were a fifth of a leaf.
  std::unique_ptr<std::unique_ptr<Behavior>[]> children_;
  const NodeInfo* info_;
  const NodeHooks* hooks_ = nullptr;
  std::uint32_t childCount_ = 0;
  Status status_ = Status::Idle;
};

// A skill with a start/running/halted life cycle (BT.CPP's stateful action): the first tick
// calls onStart, later ticks onRunning while it returns RUNNING, halt calls onHalted if it was
// running. A skill that throws fails its node; the error is traced and the robot keeps going.
class Skill : public Behavior {
 public:
  explicit Skill(const NodeConfig& config) : Behavior(config.info()) {}

 protected:
  virtual Status onStart(TickContext& ctx) = 0;
  virtual Status onRunning(TickContext& ctx) { return onStart(ctx); }
  virtual void onHalted(TickContext& ctx) { (void)ctx; }

 private:
  Status onTick(TickContext& ctx) final;
  void onHalt(TickContext& ctx) final;
};

// A synchronous skill (conditions, instantaneous actions): evaluated on every tick, never
// RUNNING. Throwing fails the node.
class SyncSkill : public Behavior {
 public:
  explicit SyncSkill(const NodeConfig& config) : Behavior(config.info()) {}

 protected:
  virtual Status evaluate(TickContext& ctx) = 0;

 private:
  Status onTick(TickContext& ctx) final;
};

// Reports a node's run-time error to the trace sink, or to stderr when nobody listens.
void reportError(TickContext& ctx, const NodeInfo* node, const std::string& message);

// Walks a behaviour tree in pre-order.
template <class F>
void forEachNode(const Behavior& root, F&& f, int depth = 0) {
  f(root, depth);
  for (const auto& c : root.children()) forEachNode(*c, f, depth + 1);
}

}  // namespace libero
