#pragma once
// The runtime of one CABSL option: current state, option and state start times, the cycles it
// was last called and last active in, the result of its action in the previous call, and its
// arguments by value. Rules: docs/state-machines.md and reference/cabsl-semantics.md §3.
#include "fsm/option_spec.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace libero {

class Option final : public Behavior {
 public:
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

  Option(const OptionSpec& spec, std::vector<std::unique_ptr<Behavior>> children);

  // A call from <SelectOption>: an option that ends the call in its initial state refuses and
  // does not count as active (it restarts fresh on its next call).
  Status tickFromSelect(TickContext& ctx);

  const OptionSpec& spec() const { return *spec_; }
  const StateSpec& state() const { return spec_->states[state_]; }
  StateKind stateKind() const { return state().kind; }
  // Times as of the option's last call, seconds of the platform clock.
  double optionTime() const { return lastNow_ - optionStart_; }
  double stateTime() const { return lastNow_ - stateStart_; }
  std::uint64_t lastCalledCycle() const { return lastCalled_; }
  const std::vector<Value>& argumentValues() const { return arguments_; }

  std::string detail() const override { return state().name; }
  bool adoptState(Behavior& previous) override;
  // Its states and transitions come from the definition, not the fingerprinted call site.
  bool reusableOnReload() const override { return false; }

  // Stops an action node that may have been running: BT.CPP's haltChild, except that an option
  // (or a SelectOption) is halted whenever it is not idle, since a target state keeps acting.
  static void stopNode(Behavior& node, bool sticky, TickContext& ctx);

 private:
  Status onTick(TickContext& ctx) override;
  void onHalt(TickContext& ctx) override;

  void activate(TickContext& ctx, bool calledRecently);
  void publishBuiltins(TickContext& ctx) const;
  const GotoSpec* firstMatch(const std::vector<GotoSpec>& gotos, TickContext& ctx);
  bool holds(const GotoSpec& g, TickContext& ctx);
  void enter(const GotoSpec& g, TickContext& ctx);
  void stopAction(TickContext& ctx);
  void runAction(TickContext& ctx);

  void copyArguments(Blackboard& bb);

  // The write counters of an argument's source and local slot when it was last copied: while
  // neither changed, the copy would write the same value again, and is skipped.
  struct ArgumentCopy {
    std::uint32_t sourceWrites = 0, localWrites = 0;
  };

  const OptionSpec* spec_;
  std::vector<std::uint8_t>
      sticky_;  // per child: an option or SelectOption (bytes, not bits: read every call)
  std::vector<Value> arguments_;
  std::vector<ArgumentCopy> copied_;
  const Blackboard* copiedInto_ = nullptr;  // the blackboard copied_ refers to (none yet)
  std::uint32_t state_;
  double optionStart_ = 0, stateStart_ = 0, lastNow_ = 0;
  std::uint64_t lastCalled_ = kNever;  // CABSL's lastSelectFrame
  std::uint64_t lastActive_ = kNever;  // CABSL's lastFrame
  Status lastAction_ = Status::Idle;   // what the action's last node returned in the previous call
  bool fromSelect_ = false;
};

// The status an option reports in a state of this kind (docs/state-machines.md, "Status").
constexpr Status statusOf(StateKind k) {
  return k == StateKind::Target    ? Status::Success
         : k == StateKind::Aborted ? Status::Failure
                                   : Status::Running;
}

}  // namespace libero
