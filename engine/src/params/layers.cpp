// The layers of a robot's parameters that do not change per tick: the role file and explicit
// overrides. Values are checked against the declaration when they are set, never at tick time.
#include <libero/tactics.hpp>

#include "params/tactics_data.hpp"

#include <cmath>

namespace libero {

bool ParameterComposer::validate(ParamId id, const Value& v, const SourceLocation& where,
                                 Diagnostics& diag, const char* layer) const {
  const ParamSpec& spec = table_.spec(id);
  if (typeOf(v) != spec.type) {
    diag.error(where, std::string(layer) + " value " + formatValue(v) + " of '" + spec.name +
                          "' is a " + std::string(toString(typeOf(v))) + "; expected a " +
                          std::string(toString(spec.type)));
    return false;
  }
  if (!inRange(spec, v)) {
    diag.error(where, std::string(layer) + " value " + formatValue(v) + " of '" + spec.name +
                          "' is outside its range " + describeRange(spec));
    return false;
  }
  return true;
}

namespace {

// Int parameters accept whole doubles (YAML and Lua have one number type for authors).
Value normalised(const ParamSpec& spec, const Value& v) {
  if (spec.type == ValueType::Int)
    if (const double* d = std::get_if<double>(&v); d && std::floor(*d) == *d && std::abs(*d) < 9e18)
      return Value(static_cast<std::int64_t>(*d));
  if (spec.type == ValueType::Double)
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v))
      return Value(static_cast<double>(*i));
  return v;
}

}  // namespace

bool ParameterComposer::setRoleLayer(const std::map<std::string, Value>& values, Diagnostics& diag,
                                     const SourceLocation& where) {
  sync();
  std::vector<std::optional<Value>> next(table_.size());
  bool ok = true;
  for (const auto& [name, value] : values) {
    ParamId id = table_.find(name);
    if (id == kNoParam) {
      diag.error(where, "role sets unknown parameter '" + name + "'",
                 didYouMean(name, table_.names()));
      ok = false;
      continue;
    }
    Value v = normalised(table_.spec(id), value);
    if (!validate(id, v, where, diag, "role"))
      ok = false;
    else
      next[id] = std::move(v);
  }
  if (ok) role_ = std::move(next), planDirty_ = true;
  return ok;
}

bool ParameterComposer::setRoleLayer(const std::map<std::string, ParamText>& values,
                                     Diagnostics& diag) {
  sync();
  std::vector<std::optional<Value>> next(table_.size());
  bool ok = true;
  for (const auto& [name, text] : values) {
    ParamId id = table_.find(name);
    if (id == kNoParam) {
      diag.error(text.where, "role sets unknown parameter '" + name + "'",
                 didYouMean(name, table_.names()));
      ok = false;
      continue;
    }
    const ParamSpec& spec = table_.spec(id);
    auto v = parseLiteral(spec.type, text.value);
    if (!v && spec.type == ValueType::Int)
      if (auto d = parseLiteral(ValueType::Double, text.value)) v = normalised(spec, *d);
    if (!v) {
      diag.error(text.where, "'" + text.value + "' is not a " + std::string(toString(spec.type)) +
                                 " (parameter '" + name + "')");
      ok = false;
    } else if (!validate(id, *v, text.where, diag, "role")) {
      ok = false;
    } else {
      next[id] = std::move(*v);
    }
  }
  if (ok) role_ = std::move(next), planDirty_ = true;
  return ok;
}

bool ParameterComposer::setOverride(const std::string& name, const Value& value,
                                    Diagnostics& diag) {
  sync();
  ParamId id = table_.find(name);
  if (id == kNoParam) {
    diag.error({}, "override of unknown parameter '" + name + "'",
               didYouMean(name, table_.names()));
    return false;
  }
  Value v = normalised(table_.spec(id), value);
  if (!validate(id, v, {}, diag, "override")) return false;
  override_[id] = std::move(v);
  planDirty_ = true;
  return true;
}

void ParameterComposer::clearOverride(const std::string& name) {
  sync();
  if (ParamId id = table_.find(name); id != kNoParam) override_[id].reset(), planDirty_ = true;
}

}  // namespace libero
