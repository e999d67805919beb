#pragma once
// The compiled form of a tactics file: what the loader (params_file.cpp, director.cpp,
// tuners.cpp) produces and the composer (composer.cpp) runs. Everything is resolved to slots,
// parameter ids and indices, so a tick never looks up a name.
#include <libero/expression.hpp>
#include <libero/tactics.hpp>

#include "script/script_compiler.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace libero {

// A condition: a compiled script, or (the fast path, no script engine needed) one bool entry,
// possibly negated, or a constant when absent.
struct Condition {
  const Expression* script = nullptr;
  SlotId slot = kNoSlot;
  bool negate = false;
  bool constant = true;  // used when neither script nor slot is set
  std::string text;
  SourceLocation where;

  // Throws ScriptError when the script fails.
  bool eval(const TickContext& ctx) const {
    if (script) return script->test(const_cast<TickContext&>(ctx));
    if (slot == kNoSlot) return constant;
    const bool* b = ctx.blackboard->get<bool>(slot);
    return (b && *b) != negate;
  }
};

struct FlagRule {
  std::string name;
  SourceLocation where;
  SlotId slot = kNoSlot;
  bool hysteresis = false;  // on/off pair instead of when
  Condition when, on, off;
  double hold = 0;  // seconds a flag stays in a state before it may change again
};

struct Setpoint {
  ParamId param = kNoParam;
  MergeMode mode = MergeMode::Override;
  Value literal;                     // for constants (converted to the parameter's type)
  double number = 0;                 // literal as a double, for numeric parameters
  const Expression* expr = nullptr;  // computed each tick when the tuner is active
  double weight = 1;                 // blend
  SourceLocation where;
};

struct Tuner {
  std::string name;
  SourceLocation where;
  Condition when;
  int priority = 0;
  std::vector<Setpoint> set;
  std::vector<std::string> exclusiveWith;
  std::vector<SourceLocation> exclusiveWhere;
};

// One setpoint in a parameter's merge order, with what the merge needs copied in so that the
// tick reads one contiguous array.
struct Contribution {
  std::uint32_t tuner;
  MergeMode mode;
  int priority;
  double number;                     // the literal, for numeric parameters
  double weight;                     // blend
  const Expression* expr = nullptr;  // computed setpoint
  const Setpoint* setpoint;
};

// A run-time conflict between two equal-priority overrides on one parameter (possible only
// between tuners declared exclusive_with each other); the message is made at load time.
struct OverrideConflict {
  ParamId param;
  std::uint32_t winner, loser;
  std::string message;
};

struct TacticsData {
  std::unique_ptr<ScriptCompiler> ownScripts;
  ScriptCompiler* scripts = nullptr;
  const ParamTable* table = nullptr;
  std::string path;
  std::vector<FlagRule> flags;
  std::vector<Tuner> tuners;
  // Per parameter id (sized to the table at load time; later parameters have none):
  // contributions[begin[p] .. begin[p+1]) in merge order (priority ascending; among equal
  // priorities the tuner defined first comes last, so it has the last word).
  std::vector<Contribution> contributions;
  std::vector<std::uint32_t> begin;
  std::vector<OverrideConflict> conflicts;
  // Trace sources: tuner i is sources[2 i] ("Pressing") and, when its result was clamped to the
  // range, sources[2 i + 1] ("Pressing (clamped)").
  std::vector<std::string> sources;

  std::size_t contributionsOf(ParamId p, const Contribution*& first) const {
    if (p + 1 >= begin.size()) return 0;
    first = contributions.data() + begin[p];
    return begin[p + 1] - begin[p];
  }
};

}  // namespace libero

namespace libero {

// The numeric value of an int or double (nullopt for other types).
inline std::optional<double> numericValue(const Value& v) {
  if (const double* d = std::get_if<double>(&v)) return *d;
  if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}
inline bool isNumeric(ValueType t) { return t == ValueType::Int || t == ValueType::Double; }
// Whether v is inside the declared range (always true for non-numeric parameters).
inline bool inRange(const ParamSpec& s, const Value& v) {
  auto d = numericValue(v);
  return !d || (*d >= s.min && *d <= s.max);
}

}  // namespace libero
