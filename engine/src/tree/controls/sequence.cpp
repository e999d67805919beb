// Sequence (BT.CPP §2.1): ticks children in order, resuming at the running child; the first
// failure halts the others and fails; all succeeded (not all skipped) succeeds.
#include "tree/controls/sequence.hpp"

namespace libero {

Sequence::Sequence(NodeConfig& config) : Behavior(config.info()) { children_ = std::move(config.children()); }

Status Sequence::onTick(TickContext& ctx) {
  if (status() == Status::Idle) skipped_ = 0;
  setStatus(Status::Running);
  const std::size_t n = childCount();
  while (index_ < n) {
    Status s = child(index_).tick(ctx);
    switch (s) {
      case Status::Running: return Status::Running;
      case Status::Failure:
        haltChildren(ctx);
        index_ = 0;
        return Status::Failure;
      case Status::Skipped: ++skipped_; [[fallthrough]];
      case Status::Success: ++index_; break;
      case Status::Idle: break;
    }
  }
  const bool allSkipped = skipped_ == n;
  haltChildren(ctx);
  index_ = 0;
  skipped_ = 0;
  return allSkipped ? Status::Skipped : Status::Success;
}

void Sequence::onHalt(TickContext& ctx) {
  index_ = 0;
  skipped_ = 0;
  haltChildren(ctx);
}

bool Sequence::adoptState(Behavior& previous) {
  auto* old = dynamic_cast<Sequence*>(&previous);
  if (!old) return false;
  index_ = old->index_;
  skipped_ = old->skipped_;
  return Behavior::adoptState(previous);
}

}  // namespace libero
