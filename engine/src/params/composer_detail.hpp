#pragma once
// The merge of one numeric parameter, shared by the composer (per tick) and explain (which
// records every step).
#include <libero/tactics.hpp>

#include "params/tactics_data.hpp"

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

// Applies the active tuners' setpoints of parameter p to `base` in merge order, then clamps the
// result to the declared range. `record`, when given, receives every setpoint (explain).
FoldResult foldNumeric(const TacticsData* d, ParamId p, const ParamSpec& spec, double base,
                       std::uint32_t baseSource, const unsigned char* active, TickContext& ctx,
                       std::vector<ParamContribution>* record);

// A composed double as the parameter's value: ints are rounded to the nearest whole number.
Value toParamValue(ValueType type, double v);

}  // namespace libero::composer_detail
