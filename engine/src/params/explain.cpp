// `explain`: every parameter's layers for the flags currently on the blackboard, with the
// value after each tuner's setpoint and the winner. Off the hot path: it allocates freely.
#include <libero/tactics.hpp>

#include "params/composer_detail.hpp"

namespace libero {

using namespace composer_detail;

std::vector<ParamExplanation> ParameterComposer::explain(TickContext& ctx) const {
  std::vector<unsigned char> active(data_ ? data_->tuners.size() : 0);
  for (std::size_t i = 0; i < active.size(); ++i) {
    try {
      active[i] = data_->tuners[i].when.eval(ctx);
    } catch (const std::exception&) {
      active[i] = 0;
    }
  }
  std::vector<ParamExplanation> out;
  for (ParamId p = 0; p < table_.size(); ++p) {
    const ParamSpec& spec = table_.spec(p);
    ParamExplanation e;
    e.name = spec.name;
    e.unit = spec.unit;
    e.type = spec.type;
    e.min = spec.min;
    e.max = spec.max;
    e.range = describeRange(spec);
    e.defaultValue = spec.defaultValue;
    const bool hasRole = p < role_.size() && role_[p];
    if (hasRole) e.role = *role_[p];
    const Value& base = hasRole ? *e.role : spec.defaultValue;
    std::uint32_t source = hasRole ? kRole : kDefault;
    Value value = base;
    if (isNumeric(spec.type)) {
      const Contribution* c = nullptr;
      const std::size_t n = data_ ? data_->contributionsOf(p, c) : 0;
      FoldResult f = n ? fold(*data_, p, *numericValue(base), source, spec.min, spec.max, c, n,
                              active.data(), ctx, &e.tuners)
                       : FoldResult{*numericValue(base), source, false};
      value = spec.type == ValueType::Int ? Value(toInt(f.value)) : Value(f.value);
      source = f.source;
      e.clamped = f.clamped;
    } else if (data_) {
      const Contribution* c = nullptr;
      const std::size_t n = data_->contributionsOf(p, c);
      for (std::size_t k = 0; k < n; ++k) {
        const Tuner& t = data_->tuners[c[k].tuner];
        const bool on = active[c[k].tuner] != 0;
        e.tuners.push_back({t.name, MergeMode::Override, t.priority, 1, on, c[k].setpoint->literal,
                            on ? c[k].setpoint->literal : Value{}});
        if (on) {
          value = c[k].setpoint->literal;
          source = kFirstTuner + 2 * c[k].tuner;
        }
      }
    }
    if (p < override_.size() && override_[p]) {
      e.override = *override_[p];
      value = *override_[p];
      source = kOverride;
    }
    e.final = value;
    // The winner's plain name: "(clamped)" is reported by the clamped field.
    e.winner = std::string(sourceName(data_, source >= kFirstTuner ? source & ~1u : source));
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace libero
