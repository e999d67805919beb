#pragma once
// <SelectOption>: CABSL's select_option. Calls the listed options in order and stops at the
// first that leaves its initial state; the others refuse by staying in their initial state.
#include <libero/behavior.hpp>

#include "load/spec.hpp"

namespace libero {

class Option;

class SelectOption final : public Behavior {
 public:
  SelectOption(const NodeInfo& info, std::vector<std::unique_ptr<Behavior>> options);
  // It caches its options (no onChildReplaced).
  bool reusableOnReload() const override { return false; }
  // The option that accepted in the last call, or -1.
  int selected() const { return selected_; }

 private:
  Status onTick(TickContext& ctx) override;
  void onHalt(TickContext& ctx) override;
  std::vector<Option*> options_;
  int selected_ = -1;
};

struct SelectOptionSpec : NodeSpec {
  std::unique_ptr<Behavior> create(const Instantiator& in) const override;
};

}  // namespace libero
