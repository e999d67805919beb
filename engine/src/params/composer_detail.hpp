#pragma once
// The merge of one numeric parameter, shared by the composer (per tick, inlined, recording
// nothing) and explain (which records every step).
#include <libero/tactics.hpp>

#include "params/tactics_data.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace libero::composer_detail {

// Trace sources by index: three layers, then two names per tuner (see TacticsData::sources).
inline constexpr std::uint32_t kDefault = 0, kRole = 1, kOverride = 2, kFirstTuner = 4;
std::string_view sourceName(const TacticsData* d, std::uint32_t source);

struct FoldResult {
  double value;
  std::uint32_t source;
  bool clamped;
};

// Traces the run-time conflict of two equal-priority overrides (only exclusive_with tuners
// can get here: any other pair is a load error).
void traceConflict(const TacticsData& d, ParamId p, std::uint32_t winner, std::uint32_t loser,
                   TickContext& ctx);

// Applies the active tuners' setpoints c[0..n) of parameter p to `base` in merge order, then
// clamps the result to [min, max]. `record`, when given, receives every setpoint (explain).
inline FoldResult fold(const TacticsData& d, ParamId p, double base, std::uint32_t baseSource,
                       double min, double max, const Contribution* c, std::size_t n,
                       const unsigned char* active, TickContext& ctx,
                       std::vector<ParamContribution>* record) {
  FoldResult r{base, baseSource, false};
  int lastOverride = -1;  // tuner and priority of the last override applied (conflict trace)
  int lastPriority = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contribution& s = c[k];
    if (record)
      record->push_back({d.tuners[s.tuner].name,
                         s.mode,
                         s.priority,
                         s.weight,
                         active[s.tuner] != 0,
                         s.setpoint->literal,
                         {}});
    if (!active[s.tuner]) continue;
    double x = s.number;
    if (s.expr) {
      try {
        x = s.expr->number(ctx);
      } catch (const std::exception& e) {
        if (ctx.trace) ctx.trace->error(nullptr, e.what());
        continue;  // a failing setpoint contributes nothing this tick
      }
      if (record) record->back().value = Value(x);
    }
    const double before = r.value;
    switch (s.mode) {
      case MergeMode::Override:
        if (lastOverride >= 0 && lastPriority == s.priority && ctx.trace)
          traceConflict(d, p, s.tuner, static_cast<std::uint32_t>(lastOverride), ctx);
        lastOverride = static_cast<int>(s.tuner);
        lastPriority = s.priority;
        r.value = x;
        break;
      case MergeMode::Min: r.value = std::min(r.value, x); break;
      case MergeMode::Max: r.value = std::max(r.value, x); break;
      case MergeMode::Sum: r.value += x; break;
      case MergeMode::Blend: r.value += s.weight * (x - r.value); break;
    }
    // The winner is the last setpoint that decided the value: an override always does, the
    // other modes when they changed it.
    if (s.mode == MergeMode::Override || r.value != before) r.source = kFirstTuner + 2 * s.tuner;
    if (record) record->back().result = Value(r.value);
  }
  if (!(r.value >= min && r.value <= max)) {
    // A NaN (a script dividing by zero) has no place in the range: keep the lower layers' value.
    r.value = std::isnan(r.value) ? base : std::clamp(r.value, min, max);
    r.clamped = true;
    if (r.source >= kFirstTuner) r.source |= 1u;  // the "(clamped)" name of the same tuner
  }
  return r;
}

// A composed double as an int parameter's value: rounded to the nearest whole number.
inline std::int64_t toInt(double v) {
  return static_cast<std::int64_t>(std::llround(std::clamp(v, -9.2e18, 9.2e18)));
}

}  // namespace libero::composer_detail
