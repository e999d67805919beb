#include "fsm/select_option.hpp"

#include "fsm/option.hpp"

namespace libero {

SelectOption::SelectOption(const NodeInfo& info, std::vector<std::unique_ptr<Behavior>> options)
    : Behavior(info) {
  setChildren(std::move(options));
  // The compiler admits only state-machine references here, so every child is an Option.
  for (const auto& c : children()) options_.push_back(static_cast<Option*>(c.get()));
}

// Returns what the last option called returned: the accepting option's status, or RUNNING
// (initial state) when all refused. Options after the accepting one were not called this cycle;
// they are stopped, as a parent option stops the action of a state it leaves.
Status SelectOption::onTick(TickContext& ctx) {
  Status last = Status::Running;
  selected_ = -1;
  for (std::size_t i = 0; i < options_.size(); ++i) {
    last = options_[i]->tickFromSelect(ctx);
    if (options_[i]->stateKind() != StateKind::Initial) {
      selected_ = static_cast<int>(i);
      for (std::size_t j = i + 1; j < options_.size(); ++j)
        Option::stopNode(*options_[j], true, ctx);
      break;
    }
  }
  return last;
}

void SelectOption::onHalt(TickContext& ctx) {
  for (Option* o : options_) Option::stopNode(*o, true, ctx);
  selected_ = -1;
}

std::unique_ptr<Behavior> SelectOptionSpec::create(const Instantiator& in) const {
  return std::make_unique<SelectOption>(info, in.makeChildren(*this));
}

}  // namespace libero
