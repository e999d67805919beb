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

void traceConflict(const TacticsData& d, ParamId p, std::uint32_t winner, std::uint32_t loser,
                   TickContext& ctx) {
  for (const auto& conflict : d.conflicts)
    if (conflict.param == p && conflict.winner == winner && conflict.loser == loser)
      ctx.trace->error(nullptr, conflict.message);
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
  plan_.resize(synced_);
  planDirty_ = true;
}

void ParameterComposer::rebuildPlan() {
  for (ParamId p = 0; p < synced_; ++p) {
    const ParamSpec& spec = table_.spec(p);
    Plan& pl = plan_[p];
    pl.baseSource = role_[p] ? kRole : kDefault;
    const Value& base = role_[p] ? *role_[p] : spec.defaultValue;
    pl.kind = override_[p]                     ? Plan::Overridden
              : spec.type == ValueType::Double ? Plan::Double
              : spec.type == ValueType::Int    ? Plan::Int
                                               : Plan::Other;
    pl.base = numericValue(base).value_or(0);
    pl.min = spec.min;
    pl.max = spec.max;
    const Contribution* c = nullptr;
    pl.count = data_ ? static_cast<std::uint32_t>(data_->contributionsOf(p, c)) : 0;
    pl.first = pl.count ? static_cast<std::uint32_t>(c - data_->contributions.data()) : 0;
  }
  planDirty_ = false;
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
  if (planDirty_) rebuildPlan();
  if (out.size() != table_.size()) out.resize(table_);
  if (data_) {
    runDirector(ctx);
    evaluateTuners(ctx);
  }
  const unsigned char* active = active_.data();
  const Contribution* all = data_ ? data_->contributions.data() : nullptr;
  for (ParamId p = 0; p < synced_; ++p) {
    const Plan& pl = plan_[p];
    std::uint32_t source = pl.baseSource;
    if (pl.kind == Plan::Double || pl.kind == Plan::Int) {
      FoldResult f = pl.count ? fold(*data_, p, pl.base, source, pl.min, pl.max, all + pl.first,
                                     pl.count, active, ctx, nullptr)
                              : FoldResult{pl.base, source, false};
      // Compare in place: rewriting an unchanged value is the common case and costs a variant copy.
      if (pl.kind == Plan::Double) {
        const double* cur = std::get_if<double>(&out.value(p));
        if (cur && *cur == f.value && source_[p] == f.source) continue;
        out.set(p, Value(f.value));
      } else {
        const std::int64_t v = toInt(f.value);
        const std::int64_t* cur = std::get_if<std::int64_t>(&out.value(p));
        if (cur && *cur == v && source_[p] == f.source) continue;
        out.set(p, Value(v));
      }
      source = f.source;
    } else {
      const Value* result = &(role_[p] ? *role_[p] : table_.spec(p).defaultValue);
      if (pl.kind == Plan::Overridden) {
        result = &*override_[p];
        source = kOverride;
      } else {
        // Non-numeric parameters take overrides only (checked at load time).
        for (std::uint32_t k = 0; k < pl.count; ++k) {
          const Contribution& c = all[pl.first + k];
          if (!active[c.tuner]) continue;
          result = &c.setpoint->literal;
          source = kFirstTuner + 2 * c.tuner;
        }
      }
      if (source_[p] == source && out.value(p) == *result) continue;
      out.set(p, *result);
    }
    source_[p] = source;
    if (ctx.trace)
      ctx.trace->parameter(table_.spec(p).name, out.value(p), sourceName(data_, source));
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
