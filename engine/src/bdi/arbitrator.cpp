// The arbitrator's life cycle: conditions, the tick (select, change intention, tick the body),
// halt, hot-reload adoption. The selection rules of each policy are in policies.cpp.
#include "bdi/arbitrator.hpp"

#include <libero/expression.hpp>

#include <limits>
#include <stdexcept>

namespace libero {

std::unique_ptr<Behavior> ArbitratorSpec::create(const Instantiator& in) const {
  return std::make_unique<Arbitrator>(*this, in.makeChildren(*this));
}

// An arbitrator reads every option's conditions on every tick.
void ArbitratorSpec::tickMemory(const MemoryRange& range) const {
  range(this, sizeof(*this));
  range(options.data(), options.size() * sizeof(ArbitratorOptionSpec));
}

Arbitrator::Arbitrator(const ArbitratorSpec& spec, std::vector<std::unique_ptr<Behavior>> children)
    : Behavior(spec.info), spec_(&spec) {
  setChildren(std::move(children));
  options_.reserve(spec.options.size());
  applicable_.resize(spec.options.size());
  reason_.reserve(256);
  auto condition = [&](const ConditionSpec& cs) {
    Condition c;
    c.kind = cs.kind;
    c.constant = cs.constant;
    c.slot = cs.slot;
    c.script = cs.script;
    if (cs.node >= 0) c.node = &child(static_cast<std::size_t>(cs.node));
    return c;
  };
  for (const ArbitratorOptionSpec& os : spec.options) {
    Option o;
    o.spec = &os;
    o.body = &child(static_cast<std::size_t>(os.body));
    if (os.bodyIsArbitrator) {
      o.bodyArbitrator = dynamic_cast<Arbitrator*>(o.body);
      if (!o.bodyArbitrator)
        throw std::logic_error("option " + os.name + ": body is not an arbitrator");
    }
    if (os.update >= 0) o.update = &child(static_cast<std::size_t>(os.update));
    o.invoke = condition(os.invoke);
    o.commit = condition(os.commit);
    options_.push_back(o);
  }
}

// <Update> behaviours run once per cycle, before any condition of this arbitrator is evaluated
// in that cycle (by its own tick or by a parent's question), whether their option is the
// intention or not: the reference's "state transition function of inactive behaviours".
void Arbitrator::prepare(TickContext& ctx) {
  if (prepared_ == ctx.cycle) return;
  prepared_ = ctx.cycle;
  for (Option& o : options_) {
    if (!o.update) continue;
    const Status s = o.update->tick(ctx);
    if (isCompleted(s)) o.update->reset();
  }
}

bool Arbitrator::test(Condition& c, Option& o, bool commitment, TickContext& ctx) {
  switch (c.kind) {
    case ConditionKind::Constant: return c.constant;
    case ConditionKind::BodyRunning: return o.last == Status::Running;
    case ConditionKind::BodyGeneric:
      return commitment ? o.bodyArbitrator->commitment(ctx) : o.bodyArbitrator->invocation(ctx);
    default: break;
  }
  if (c.stamp == ctx.cycle) return c.value;
  bool v = false;
  switch (c.kind) {
    case ConditionKind::Entry: {
      const bool* b = ctx.blackboard->get<bool>(c.slot);
      v = b && *b;
      break;
    }
    case ConditionKind::Script: try { v = c.script->test(ctx);
      } catch (const ScriptError& e) {
        reportError(ctx, &info(), e.what());  // a failing condition counts as false
      }
      break;
    case ConditionKind::Node: {
      // A condition is a question, not an activity: it is asked afresh every cycle.
      const Status s = c.node->tick(ctx);
      if (s == Status::Running)
        c.node->halt(ctx);
      else
        c.node->reset();
      v = s == Status::Success;
      break;
    }
    default: break;
  }
  c.stamp = ctx.cycle;
  c.value = v;
  return v;
}

double Arbitrator::utility(int k, TickContext& ctx) {
  const UtilitySpec& u = options_[static_cast<std::size_t>(k)].spec->utility;
  double v = -std::numeric_limits<double>::infinity();
  switch (u.kind) {
    case UtilitySpec::Kind::Constant: v = u.constant; break;
    case UtilitySpec::Kind::Entry:
      if (const double* d = ctx.blackboard->get<double>(u.slot)) v = *d;
      break;
    case UtilitySpec::Kind::Script: try { v = u.script->number(ctx);
      } catch (const ScriptError& e) {
        reportError(ctx, &info(), e.what());
      }
      break;
    case UtilitySpec::Kind::None: break;
  }
  return v != v ? -std::numeric_limits<double>::infinity() : v;  // NaN never wins
}

bool Arbitrator::invocation(TickContext& ctx) {
  prepare(ctx);
  if (spec_->policy == Policy::Sequence) return nextStage(0, ctx).kind == NextKind::Stage;
  for (int k = 0; k < static_cast<int>(options_.size()); ++k)
    if (invoked(k, ctx)) return true;
  return false;
}

bool Arbitrator::commitment(TickContext& ctx) {
  prepare(ctx);
  if (spec_->policy == Policy::Sequence)
    return current_ >= 0 &&
           (committed(current_, ctx) || nextStage(current_ + 1, ctx).kind == NextKind::Stage);
  if (current_ >= 0 && committed(current_, ctx)) return true;
  return invocation(ctx);
}

Status Arbitrator::onTick(TickContext& ctx) {
  prepare(ctx);
  const Selection s = select(ctx);
  if (s.option != current_) changeIntention(s, ctx);
  if (current_ < 0) return s.cause == Cause::SequenceDone ? Status::Success : Status::Failure;
  Option& o = options_[static_cast<std::size_t>(current_)];
  const Status r = o.body->tick(ctx);
  o.last = r;
  // A finished body that stays the intention (its commitment still holds) starts afresh next tick.
  if (isCompleted(r)) o.body->reset();
  return Status::Running;
}

// Loose control of the old intention (halt of its body) happens here, in the same tick and
// before the new intention's body gets its first tick (its gain control).
void Arbitrator::changeIntention(const Selection& s, TickContext& ctx) {
  const int from = current_;
  current_ = s.option;
  if (ctx.trace) traceChange(s, from, ctx);
  if (from >= 0) {
    Option& old = options_[static_cast<std::size_t>(from)];
    haltChild(*old.body, ctx);
    old.last = Status::Idle;
  }
  if (current_ >= 0) options_[static_cast<std::size_t>(current_)].last = Status::Idle;
}

void Arbitrator::onHalt(TickContext& ctx) {
  if (current_ >= 0) {
    Selection s;
    s.cause = Cause::Halted;
    changeIntention(s, ctx);
  }
  haltChildren(ctx);  // <Update> behaviours and anything a condition left behind
  for (Option& o : options_) o.last = Status::Idle;
  prepared_ = ~std::uint64_t{0};
}

std::string Arbitrator::detail() const {
  return current_ < 0 ? std::string() : options_[static_cast<std::size_t>(current_)].spec->name;
}

bool Arbitrator::adoptState(Behavior& previous) {
  auto* old = dynamic_cast<Arbitrator*>(&previous);
  if (!old || old->spec_->policy != spec_->policy || old->options_.size() != options_.size())
    return false;
  for (std::size_t i = 0; i < options_.size(); ++i)
    if (old->options_[i].spec->name != options_[i].spec->name) return false;
  current_ = old->current_;
  for (std::size_t i = 0; i < options_.size(); ++i) options_[i].last = old->options_[i].last;
  return Behavior::adoptState(previous);
}

}  // namespace libero
