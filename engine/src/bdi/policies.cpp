// The selection rule of each policy: which option is the intention i_t, given the previous
// intention i_{t-1} (current_) and the conditions of this cycle. Equations in
// docs/arbitrators.md; conditions are evaluated lazily, in the order the rule needs them.
#include "bdi/arbitrator.hpp"

#include <random>

namespace libero {

Arbitrator::Selection Arbitrator::select(TickContext& ctx) {
  switch (spec_->policy) {
    case Policy::Priority: return selectPriority(ctx);
    case Policy::FinishPlan: return selectFinishPlan(ctx);
    case Policy::Random: return selectRandom(ctx);
    case Policy::Utility: return selectUtility(ctx);
    case Policy::Sequence: return selectSequence(ctx);
  }
  return {};
}

// i_t = the highest-priority element of A_t = {o | invoc_o} ∪ {i_{t-1} | commit_{i_{t-1}}}.
Arbitrator::Selection Arbitrator::selectPriority(TickContext& ctx) {
  const int n = static_cast<int>(options_.size());
  for (int k = 0; k < n; ++k) {
    if (k == current_) {
      if (committed(k, ctx) || invoked(k, ctx)) return {k, Cause::Kept};
    } else if (invoked(k, ctx)) {
      return {k, current_ < 0   ? Cause::Invoked
                 : k < current_ ? Cause::HigherPriority
                                : Cause::CommitEnded};
    }
  }
  return {-1, Cause::NoneApplicable};
}

// i_t = i_{t-1} while committed, else the highest-priority element of A_t.
Arbitrator::Selection Arbitrator::selectFinishPlan(TickContext& ctx) {
  if (current_ >= 0 && committed(current_, ctx)) return {current_, Cause::Kept};
  const int n = static_cast<int>(options_.size());
  for (int k = 0; k < n; ++k)
    if (invoked(k, ctx)) return {k, k == current_ ? Cause::Kept : lostOrFirst()};
  return {-1, Cause::NoneApplicable};
}

// i_t = i_{t-1} while committed, else drawn from A_t with probability proportional to weight.
Arbitrator::Selection Arbitrator::selectRandom(TickContext& ctx) {
  if (current_ >= 0 && committed(current_, ctx)) return {current_, Cause::Kept};
  const int n = static_cast<int>(options_.size());
  int count = 0;
  double total = 0;
  for (int k = 0; k < n; ++k) {
    if (!invoked(k, ctx)) continue;
    applicable_[static_cast<std::size_t>(count++)] = k;
    total += options_[static_cast<std::size_t>(k)].spec->weight;
  }
  if (count == 0) return {-1, Cause::NoneApplicable};
  int chosen = applicable_[static_cast<std::size_t>(count - 1)];
  if (!ctx.rng) {
    // Reproducibility needs the run's seeded source; without one, be deterministic and say so.
    if (!reportedNoRng_)
      reportError(
          ctx, &info(),
          "random arbitrator ticked without a random source; using the first applicable option");
    reportedNoRng_ = true;
    chosen = applicable_[0];
  } else {
    double u = std::uniform_real_distribution<double>(0.0, total)(*ctx.rng);
    for (int i = 0; i < count; ++i) {
      const int k = applicable_[static_cast<std::size_t>(i)];
      u -= options_[static_cast<std::size_t>(k)].spec->weight;
      if (u < 0) {
        chosen = k;
        break;
      }
    }
  }
  Selection s{chosen, chosen == current_ ? Cause::Kept : Cause::Drawn};
  s.applicable = count;
  return s;
}

// The applicable option of highest utility; the intention (if still applicable) is replaced
// only by an option whose utility exceeds its own by more than the margin. Ties keep the
// earlier option.
Arbitrator::Selection Arbitrator::selectUtility(TickContext& ctx) {
  const int n = static_cast<int>(options_.size());
  int best = -1;
  double bestUtility = 0, currentUtility = 0;
  bool currentApplicable = false;
  for (int k = 0; k < n; ++k) {
    const bool applicable = k == current_ ? committed(k, ctx) || invoked(k, ctx) : invoked(k, ctx);
    if (!applicable) continue;
    const double u = utility(k, ctx);
    if (k == current_) currentApplicable = true, currentUtility = u;
    if (best < 0 || u > bestUtility) best = k, bestUtility = u;
  }
  if (best < 0) return {-1, Cause::NoneApplicable};
  Selection s;
  if (currentApplicable) {
    if (best == current_ || !(bestUtility > currentUtility + spec_->margin))
      return {current_, Cause::Kept};
    s = {best, Cause::BetterUtility};
  } else {
    s = {best, lostOrFirst()};
  }
  s.utility = bestUtility;
  s.previousUtility = currentUtility;
  return s;
}

// The first stage from `from` on whose invocation holds, passing over skippable stages whose
// invocation is false. A non-skippable stage whose invocation is false breaks the search; running
// past the last stage is the end of the sequence.
Arbitrator::Next Arbitrator::nextStage(int from, TickContext& ctx) {
  const int n = static_cast<int>(options_.size());
  for (int j = from; j < n; ++j) {
    if (invoked(j, ctx)) return {NextKind::Stage, j};
    if (!options_[static_cast<std::size_t>(j)].spec->skippable) return {NextKind::Broken, j};
  }
  return {NextKind::End, -1};
}

// Eq. 9 and 12, with skippable stages: keep the stage while committed (an interruptible one
// only until a next stage's invocation holds); then the next stage whose invocation holds, or
// the end of the sequence.
Arbitrator::Selection Arbitrator::selectSequence(TickContext& ctx) {
  if (current_ < 0) {
    const Next first = nextStage(0, ctx);
    if (first.kind == NextKind::Stage) return {first.stage, Cause::Invoked};
    return {-1, Cause::NoneApplicable};
  }
  if (committed(current_, ctx)) {
    if (options_[static_cast<std::size_t>(current_)].spec->interruptible) {
      const Next next = nextStage(current_ + 1, ctx);
      if (next.kind == NextKind::Stage) return {next.stage, Cause::Interrupted};
    }
    return {current_, Cause::Kept};
  }
  const Next next = nextStage(current_ + 1, ctx);
  switch (next.kind) {
    case NextKind::Stage: return {next.stage, Cause::NextStage};
    case NextKind::End: return {-1, Cause::SequenceDone};
    case NextKind::Broken: {
      Selection s{-1, Cause::SequenceBroken};
      s.blocker = next.stage;
      return s;
    }
  }
  return {};
}

}  // namespace libero
