// One robot's parameter composition: default -> role -> tuners (in merge order) -> range ->
// explicit override. Runs once per tick with no lookup and no allocation in steady state.
#include <libero/tactics.hpp>

#include "params/composer_detail.hpp"

#include <algorithm>
#include <cmath>

namespace libero {

namespace composer_detail {

std::string_view sourceName(const TacticsData* d, std::uint32_t source) {
  switch (source) {
    case kDefault: return "default";
    case kRole: return "role";
    case kOverride: return "override";
    default: return d->sources[source - kFirstTuner];
  }
}

FoldResult foldNumeric(const TacticsData* d, ParamId p, const ParamSpec& spec, double base,
                       std::uint32_t baseSource, const unsigned char* active, TickContext& ctx,
                       std::vector<ParamContribution>* record) {
  FoldResult r{base, baseSource, false};
  if (!d) return r;
  const Contribution* c = nullptr;
  const std::size_t n = d->contributionsOf(p, c);
  int lastOverride = -1;  // tuner of the last override applied, for the run-time conflict trace
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t t = c[k].tuner;
    const Setpoint& sp = *c[k].setpoint;
    const Tuner& tuner = d->tuners[t];
    if (record)
      record->push_back(
          {tuner.name, sp.mode, tuner.priority, sp.weight, active[t] != 0, sp.literal, {}});
    if (!active[t]) continue;
    double x = sp.number;
    if (sp.expr) {
      try {
        x = sp.expr->number(ctx);
      } catch (const std::exception& e) {
        if (ctx.trace) ctx.trace->error(nullptr, e.what());
        continue;  // a failing setpoint contributes nothing this tick
      }
      if (record) record->back().value = Value(x);
    }
    const double before = r.value;
    switch (sp.mode) {
      case MergeMode::Override:
        if (lastOverride >= 0 && d->tuners[lastOverride].priority == tuner.priority && ctx.trace) {
          for (const auto& conflict : d->conflicts)
            if (conflict.param == p && conflict.winner == t &&
                conflict.loser == static_cast<std::uint32_t>(lastOverride))
              ctx.trace->error(nullptr, conflict.message);
        }
        lastOverride = static_cast<int>(t);
        r.value = x;
        break;
      case MergeMode::Min: r.value = std::min(r.value, x); break;
      case MergeMode::Max: r.value = std::max(r.value, x); break;
      case MergeMode::Sum: r.value += x; break;
      case MergeMode::Blend: r.value += sp.weight * (x - r.value); break;
    }
    // The winner is the last setpoint that decided the value: an override always does, the
    // other modes when they changed it.
    if (sp.mode == MergeMode::Override || r.value != before) r.source = kFirstTuner + 2 * t;
    if (record) record->back().result = Value(r.value);
  }
  if (r.value < spec.min || r.value > spec.max || std::isnan(r.value)) {
    // A NaN (a script dividing by zero) has no place in the range: keep the lower layers' value.
    r.value = std::isnan(r.value) ? base : std::clamp(r.value, spec.min, spec.max);
    r.clamped = true;
    if (r.source >= kFirstTuner) r.source |= 1u;  // the "(clamped)" name of the same tuner
  }
  return r;
}

Value toParamValue(ValueType type, double v) {
  if (type == ValueType::Int) {
    v = std::clamp(v, -9.2e18, 9.2e18);
    return Value(static_cast<std::int64_t>(std::llround(v)));
  }
  return Value(v);
}

}  // namespace composer_detail

using namespace composer_detail;

ParameterComposer::ParameterComposer(const ParamTable& table, const Tactics* tactics)
    : table_(table), tactics_(tactics), data_(tactics ? &tactics->data() : nullptr) {
  if (data_) {
    flags_.resize(data_->flags.size());
    active_.resize(data_->tuners.size());
  }
  sync();
}

void ParameterComposer::sync() {
  if (synced_ == table_.size()) return;
  synced_ = table_.size();
  role_.resize(synced_);
  override_.resize(synced_);
  source_.resize(synced_, kDefault);
}

void ParameterComposer::evaluateTuners(TickContext& ctx) {
  for (std::size_t i = 0; i < data_->tuners.size(); ++i) {
    try {
      active_[i] = data_->tuners[i].when.eval(ctx);
    } catch (const std::exception& e) {
      active_[i] = 0;
      if (ctx.trace) ctx.trace->error(nullptr, e.what());
    }
  }
}

void ParameterComposer::compose(TickContext& ctx, Parameters& out) {
  sync();
  if (out.size() != table_.size()) out.resize(table_);
  if (data_) {
    runDirector(ctx);
    evaluateTuners(ctx);
  }
  const unsigned char* active = active_.data();
  for (ParamId p = 0; p < synced_; ++p) {
    const ParamSpec& spec = table_.spec(p);
    const Value& base = role_[p] ? *role_[p] : spec.defaultValue;
    std::uint32_t source = role_[p] ? kRole : kDefault;
    const Value* result = &base;
    Value number;
    if (override_[p]) {
      result = &*override_[p];
      source = kOverride;
    } else if (isNumeric(spec.type)) {
      FoldResult f = foldNumeric(data_, p, spec, *numericValue(base), source, active, ctx, nullptr);
      number = toParamValue(spec.type, f.value);
      result = &number;
      source = f.source;
    } else if (data_) {
      // Non-numeric parameters take overrides only (checked at load time).
      const Contribution* c = nullptr;
      const std::size_t n = data_->contributionsOf(p, c);
      for (std::size_t k = 0; k < n; ++k) {
        if (!active[c[k].tuner]) continue;
        result = &c[k].setpoint->literal;
        source = kFirstTuner + 2 * c[k].tuner;
      }
    }
    if (source_[p] == source && out.value(p) == *result) continue;
    out.set(p, *result);
    source_[p] = source;
    if (ctx.trace) ctx.trace->parameter(spec.name, *result, sourceName(data_, source));
  }
}

void ParameterComposer::attach(Agent& agent) {
  agent.beforeTick = [this](Agent& a, TickContext& ctx) { compose(ctx, a.parameters()); };
}

bool ParameterComposer::forceFlag(const std::string& name, bool value) {
  if (!data_) return false;
  for (std::size_t i = 0; i < data_->flags.size(); ++i) {
    if (data_->flags[i].name != name) continue;
    flags_[i].forced = value ? 1 : 0;
    return true;
  }
  return false;
}

}  // namespace libero
