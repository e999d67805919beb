#pragma once
// The BDI arbitrator of the Brainstormers Tribots as a Behavior (docs/arbitrators.md): each
// tick it determines the applicable options, selects the intention by its policy and ticks the
// intention's body. Its own generic invocation and commitment let a parent arbitrator use it as
// an option without writing conditions for it.
#include "bdi/arbitrator_spec.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace libero {

class Arbitrator final : public Behavior {
 public:
  Arbitrator(const ArbitratorSpec& spec, std::vector<std::unique_ptr<Behavior>> children);

  // The arbitrator's generic conditions (priority/finish plan/random/utility: invoc = OR invoc_o,
  // commit = invoc OR commit of the intention; sequence: eq. 10 and 11). Each condition is
  // evaluated at most once per cycle, so a parent's question and this arbitrator's own selection
  // in the same tick see the same answers.
  bool invocation(TickContext& ctx);
  bool commitment(TickContext& ctx);

  // The current intention: an index into spec().options, or -1.
  int intention() const { return current_; }
  const ArbitratorSpec& spec() const { return *spec_; }
  std::string detail() const override;
  bool adoptState(Behavior& previous) override;
  // Its options come from the definition, not the fingerprinted call site.
  bool reusableOnReload() const override { return false; }

  // Why an intention changed; turned into the trace's reason text.
  enum class Cause : std::uint8_t {
    Kept,            // no change
    Invoked,         // no intention before; the chosen option's invocation holds
    HigherPriority,  // priority: a higher option became applicable
    CommitEnded,     // the intention's commitment (and invocation) became false; next by policy
    Drawn,           // random: drawn among the applicable options
    BetterUtility,   // utility: another option beats the intention by more than the margin
    NextStage,       // sequence: the stage's commitment ended, the next stage's invocation holds
    Interrupted,     // sequence: an interruptible stage, the next stage's invocation holds
    SequenceDone,    // sequence: the last stage ended (or only skippable stages were left)
    SequenceBroken,  // sequence: the next non-skippable stage's invocation is false
    NoneApplicable,  // the applicable set is empty
    Halted,          // halt() of the arbitrator
  };
  struct Selection {
    int option = -1;
    Cause cause = Cause::Kept;
    int blocker = -1;    // SequenceBroken: the stage whose invocation is false
    int applicable = 0;  // Drawn: how many options were applicable
    double utility = 0, previousUtility = 0;
  };

 private:
  struct Condition {
    ConditionKind kind = ConditionKind::Constant;
    bool constant = false;
    SlotId slot = kNoSlot;
    const Expression* script = nullptr;
    Behavior* node = nullptr;
    std::uint64_t stamp = ~std::uint64_t{0};  // cycle of the cached value
    bool value = false;
  };
  struct Option {
    const ArbitratorOptionSpec* spec = nullptr;
    Behavior* body = nullptr;
    Arbitrator* bodyArbitrator = nullptr;  // when the body is an arbitrator
    Behavior* update = nullptr;
    Condition invoke;
    Condition commit;
    Status last = Status::Idle;  // the body's last tick result
  };
  enum class NextKind : std::uint8_t { Stage, End, Broken };
  struct Next {
    NextKind kind;
    int stage;  // Stage: the stage; Broken: the stage whose invocation is false
  };

  Status onTick(TickContext& ctx) override;
  void onHalt(TickContext& ctx) override;
  // Hot reload moved a leaf child (engine/src/reload/adopt.cpp): re-point the cached options.
  void onChildReplaced(Behavior& before, Behavior& after) override {
    for (auto& o : options_) {
      for (Behavior** p : {&o.body, &o.update, &o.invoke.node, &o.commit.node})
        if (*p == &before) *p = &after;
    }
  }

  void prepare(TickContext& ctx);
  bool test(Condition& c, Option& o, bool commitment, TickContext& ctx);
  bool invoked(int k, TickContext& ctx) {
    return test(options_[k].invoke, options_[k], false, ctx);
  }
  bool committed(int k, TickContext& ctx) {
    return test(options_[k].commit, options_[k], true, ctx);
  }
  double utility(int k, TickContext& ctx);

  Selection select(TickContext& ctx);
  Selection selectPriority(TickContext& ctx);
  Selection selectFinishPlan(TickContext& ctx);
  Selection selectRandom(TickContext& ctx);
  Selection selectUtility(TickContext& ctx);
  Selection selectSequence(TickContext& ctx);
  Next nextStage(int from, TickContext& ctx);
  Cause lostOrFirst() const { return current_ < 0 ? Cause::Invoked : Cause::CommitEnded; }

  void changeIntention(const Selection& s, TickContext& ctx);
  void traceChange(const Selection& s, int from, TickContext& ctx);

  const ArbitratorSpec* spec_;
  std::vector<Option> options_;
  std::vector<int> applicable_;  // scratch for the random draw, sized once
  std::string reason_;           // scratch for trace reasons, reused
  int current_ = -1;
  std::uint64_t prepared_ = ~std::uint64_t{0};  // cycle whose <Update> behaviours ran
  bool reportedNoRng_ = false;
};

}  // namespace libero
