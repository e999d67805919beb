// The reason text of an intention change: which condition became true or false. Built only when
// a trace sink listens, into a buffer the arbitrator reuses.
#include "bdi/arbitrator.hpp"

#include <charconv>

namespace libero {

namespace {

void appendNumber(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
  out.append(buf, r.ptr);
}

}  // namespace

void Arbitrator::traceChange(const Selection& s, int from, TickContext& ctx) {
  const auto name = [&](int k) -> const std::string& {
    return options_[static_cast<std::size_t>(k)].spec->name;
  };
  std::string& r = reason_;
  r.clear();
  const bool sequence = spec_->policy == Policy::Sequence;
  // What ended the old intention.
  switch (s.cause) {
    case Cause::CommitEnded:
    case Cause::NextStage:
    case Cause::SequenceDone:
    case Cause::SequenceBroken:
    case Cause::NoneApplicable:
    case Cause::Drawn:
      if (from >= 0) r.append(name(from)).append(": commit became false; ");
      break;
    case Cause::Interrupted: r.append(name(from)).append(" is interruptible; "); break;
    default: break;
  }
  // Why the new one was chosen.
  switch (s.cause) {
    case Cause::Invoked:
    case Cause::CommitEnded:
      r.append(name(s.option)).append(": invoke is true");
      if (!sequence && spec_->policy != Policy::Utility) r.append(" (highest priority)");
      if (spec_->policy == Policy::Utility) r.append(" (highest utility)");
      break;
    case Cause::HigherPriority:
      r.append(name(s.option))
          .append(": invoke became true (higher priority than ")
          .append(name(from))
          .append(")");
      break;
    case Cause::Drawn:
      r.append(name(s.option)).append(": drawn among ");
      appendNumber(r, s.applicable);
      r.append(" applicable options");
      break;
    case Cause::BetterUtility:
      r.append(name(s.option)).append(": utility ");
      appendNumber(r, s.utility);
      r.append(" exceeds ").append(name(from)).append("'s ");
      appendNumber(r, s.previousUtility);
      r.append(" by more than the margin ");
      appendNumber(r, spec_->margin);
      break;
    case Cause::NextStage:
      r.append("next stage ").append(name(s.option)).append(": invoke is true");
      break;
    case Cause::Interrupted:
      r.append("next stage ").append(name(s.option)).append(": invoke became true");
      break;
    case Cause::SequenceDone: r.append("no further stage: sequence complete"); break;
    case Cause::SequenceBroken:
      r.append("next stage ").append(name(s.blocker)).append(": invoke is false: sequence ends");
      break;
    case Cause::NoneApplicable: r.append("no option's invoke is true"); break;
    case Cause::Halted: r.append("arbitrator halted"); break;
    case Cause::Kept: break;
  }
  // Skippable stages passed over on the way (sequence only).
  if (sequence && s.option >= 0) {
    const int first = s.cause == Cause::Invoked ? 0 : from + 1;
    if (first < s.option) {
      r.append(" (skipped ");
      for (int k = first; k < s.option; ++k) r.append(k == first ? "" : ", ").append(name(k));
      r.append(": skippable, invoke false)");
    }
  }
  if (s.cause == Cause::SequenceDone && from + 1 < static_cast<int>(options_.size())) {
    r.append(" (skipped ");
    for (int k = from + 1; k < static_cast<int>(options_.size()); ++k)
      r.append(k == from + 1 ? "" : ", ").append(name(k));
    r.append(": skippable, invoke false)");
  }
  const std::string_view none;
  ctx.trace->intention(info(), from >= 0 ? std::string_view(name(from)) : none,
                       s.option >= 0 ? std::string_view(name(s.option)) : none, r);
}

}  // namespace libero
