#include "fsm/option.hpp"

#include "fsm/select_option.hpp"

namespace libero {

namespace {

// CABSL's activation test: the cycle is this one or the previous one.
bool recent(std::uint64_t last, std::uint64_t now) {
  return last != Option::kNever && (last == now || last + 1 == now);
}

bool isSticky(const Behavior& b) {
  return dynamic_cast<const Option*>(&b) != nullptr ||
         dynamic_cast<const SelectOption*>(&b) != nullptr;
}

}  // namespace

std::string_view toString(StateKind k) {
  switch (k) {
    case StateKind::Normal: return "state";
    case StateKind::Initial: return "initial state";
    case StateKind::Target: return "target state";
    case StateKind::Aborted: return "aborted state";
  }
  return "?";
}

std::unique_ptr<Behavior> OptionSpec::create(const Instantiator& in) const {
  return std::make_unique<Option>(*this, in.makeChildren(*this));
}

// An option reads its spec's tables on every call: the state, its transitions, the common one.
void OptionSpec::tickMemory(const MemoryRange& range) const {
  auto items = [&](const auto& v) { range(v.data(), v.size() * sizeof(v[0])); };
  range(this, sizeof(*this));
  items(states);
  for (const StateSpec& s : states) items(s.transitions);
  items(common);
  items(arguments);
  items(constants);
  items(variables);
}

Option::Option(const OptionSpec& spec, std::vector<std::unique_ptr<Behavior>> children)
    : Behavior(spec.info),
      spec_(&spec),
      arguments_(spec.arguments.size()),
      copied_(spec.arguments.size()),
      state_(spec.initial) {
  setChildren(std::move(children));
  for (const auto& c : Behavior::children()) sticky_.push_back(isSticky(*c));
}

Status Option::tickFromSelect(TickContext& ctx) {
  fromSelect_ = true;
  Status s = tick(ctx);
  fromSelect_ = false;
  return s;
}

void Option::stopNode(Behavior& node, bool sticky, TickContext& ctx) {
  if (node.status() == Status::Running || (sticky && node.status() != Status::Idle))
    node.halt(ctx);
  else
    node.reset();
}

Status Option::onTick(TickContext& ctx) {
  lastNow_ = ctx.time;
  const bool called = recent(lastCalled_, ctx.cycle);
  if (!recent(lastActive_, ctx.cycle)) activate(ctx, called);
  if (!called) lastAction_ = Status::Idle;

  // Most options have no arguments and write no built-in: skip both calls.
  if (!arguments_.empty()) copyArguments(ctx.bb());
  if (spec_->builtins.writeAny) publishBuiltins(ctx);

  // At most one transition per call; any goto of the common transition skips the state's own.
  const GotoSpec* g = spec_->common.empty() ? nullptr : firstMatch(spec_->common, ctx);
  if (!g) g = firstMatch(state().transitions, ctx);
  if (g) enter(*g, ctx);

  runAction(ctx);
  lastCalled_ = ctx.cycle;
  if (!(fromSelect_ && stateKind() == StateKind::Initial)) lastActive_ = ctx.cycle;
  return statusOf(stateKind());
}

// Arguments are copied by value on every call: from the source slot when it holds a value, else
// the default. A copy is skipped when neither the source nor the local slot was written since
// the last one (same blackboard): it would write the same value.
void Option::copyArguments(Blackboard& bb) {
  const bool fresh = copiedInto_ != &bb;
  copiedInto_ = &bb;
  for (std::size_t i = 0; i < arguments_.size(); ++i) {
    const ArgumentSpec& a = spec_->arguments[i];
    ArgumentCopy& c = copied_[i];
    const std::uint32_t sourceWrites = a.source != kNoSlot ? bb.writeCount(a.source) : 0;
    if (!fresh && c.sourceWrites == sourceWrites && c.localWrites == bb.writeCount(a.local))
      continue;
    if (a.source != kNoSlot && bb.has(a.source))
      bb.read(a.source, arguments_[i]);
    else
      arguments_[i] = a.fallback;
    bb.setValue(a.local, arguments_[i]);
    c = {sourceWrites, bb.writeCount(a.local)};
  }
}

// The first call after a cycle without a call: restart in the initial state with fresh times,
// variables and constants. A refusing option of a SelectOption (called, but not active, and
// still in its initial state) keeps its initial action's nodes running.
void Option::activate(TickContext& ctx, bool calledRecently) {
  if (!(calledRecently && stateKind() == StateKind::Initial)) stopAction(ctx);
  state_ = spec_->initial;
  optionStart_ = stateStart_ = ctx.time;
  for (const auto& v : spec_->variables) ctx.bb().setValue(v.local, v.init);
  for (const auto& c : spec_->constants)
    ctx.bb().setValue(c.local, c.param != kNoParam ? ctx.params->value(c.param) : c.value);
}

void Option::publishBuiltins(TickContext& ctx) const {
  const BuiltinSlots& b = spec_->builtins;
  Blackboard& bb = ctx.bb();
  if (b.writeStateTime) bb.set(b.stateTime, double(ctx.time - stateStart_));
  if (b.writeOptionTime) bb.set(b.optionTime, double(ctx.time - optionStart_));
  if (b.writeActionDone) bb.set(b.actionDone, bool(lastAction_ == Status::Success));
  if (b.writeActionAborted) bb.set(b.actionAborted, bool(lastAction_ == Status::Failure));
}

const GotoSpec* Option::firstMatch(const std::vector<GotoSpec>& gotos, TickContext& ctx) {
  for (const GotoSpec& g : gotos) {
    // Native comparisons inline; holds() (which may catch a script error) for the rest.
    const bool yes =
        g.builtin.valid()
            ? g.builtin.test(ctx.time - stateStart_, ctx.time - optionStart_,
                             lastAction_ == Status::Success, lastAction_ == Status::Failure)
            : holds(g, ctx);
    if (yes) return &g;
  }
  return nullptr;
}

// A goto's condition node or script (firstMatch tests the native conditions itself).
bool Option::holds(const GotoSpec& g, TickContext& ctx) {
  if (g.conditionNode >= 0) {
    // A condition node answers each time it is asked: SUCCESS is true, anything else false; it is
    // never left running between evaluations.
    Behavior& node = child(static_cast<std::size_t>(g.conditionNode));
    const Status s = node.tick(ctx);
    if (s == Status::Running)
      node.halt(ctx);
    else
      node.reset();
    return s == Status::Success;
  }
  if (g.script) {
    try {
      return g.script->test(ctx);
    } catch (const ScriptError& e) {
      reportError(ctx, &info(), e.what());  // a failing condition is false; the option goes on
      return false;
    }
  }
  return true;  // an unconditional goto
}

void Option::enter(const GotoSpec& g, TickContext& ctx) {
  if (g.target == state_) return;  // a self-goto keeps state_time
  stopAction(ctx);
  if (ctx.trace)
    ctx.trace->transition(info(), state().name, spec_->states[g.target].name, g.reason);
  state_ = g.target;
  stateStart_ = ctx.time;
  if (spec_->builtins.writeStateTime) ctx.bb().set(spec_->builtins.stateTime, 0.0);
}

void Option::stopAction(TickContext& ctx) {
  const StateSpec& s = state();
  for (std::uint32_t i = s.actionBegin; i < s.actionEnd; ++i) stopNode(child(i), sticky_[i], ctx);
}

// Every node of the action runs, in order; the last one's result is what action_done and
// action_aborted report in the next call. A finished plain node is reset so that it runs again
// next cycle (options and SelectOptions keep their own state).
void Option::runAction(TickContext& ctx) {
  const StateSpec& s = state();
  Status last = Status::Idle;
  for (std::uint32_t i = s.actionBegin; i < s.actionEnd; ++i) {
    Behavior& node = child(i);
    last = node.tick(ctx);
    if (isCompleted(last) && !sticky_[i]) node.reset();
  }
  lastAction_ = last;
}

void Option::onHalt(TickContext& ctx) {
  stopAction(ctx);
  state_ = spec_->initial;
  lastCalled_ = lastActive_ = kNever;
  lastAction_ = Status::Idle;
}

bool Option::adoptState(Behavior& previous) {
  auto* old = dynamic_cast<Option*>(&previous);
  if (!old) return false;
  const std::string& name = old->state().name;
  for (std::uint32_t i = 0; i < spec_->states.size(); ++i) {
    if (spec_->states[i].name != name) continue;
    Behavior::adoptState(previous);
    state_ = i;
    optionStart_ = old->optionStart_;
    stateStart_ = old->stateStart_;
    lastNow_ = old->lastNow_;
    lastCalled_ = old->lastCalled_;
    lastActive_ = old->lastActive_;
    lastAction_ = old->lastAction_;
    if (arguments_.size() == old->arguments_.size()) arguments_ = old->arguments_;
    return true;
  }
  return false;
}

}  // namespace libero
