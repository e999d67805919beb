#include <libero/params.hpp>

namespace libero {

// Two declarations of one parameter must agree in everything a value depends on: a skill tuned
// for a default and a range must not silently run with another file's.
bool sameDeclaration(const ParamSpec& a, const ParamSpec& b) {
  return a.type == b.type && a.defaultValue == b.defaultValue && a.min == b.min && a.max == b.max &&
         a.unit == b.unit;
}

std::string describeRange(const ParamSpec& s) {
  if (s.type != ValueType::Int && s.type != ValueType::Double) return std::string(toString(s.type));
  auto num = [](double d) {
    if (d <= -1e300) return std::string("-inf");
    if (d >= 1e300) return std::string("inf");
    return formatValue(Value(d));
  };
  std::string out = "[" + num(s.min) + ", " + num(s.max) + "]";
  if (!s.unit.empty()) out += " " + s.unit;
  return out;
}

std::string describeDeclaration(const ParamSpec& s) {
  return std::string(toString(s.type)) + " default " + formatValue(s.defaultValue) +
         (s.type == ValueType::Int || s.type == ValueType::Double ? " in " + describeRange(s)
                                                                  : std::string());
}

ParamId ParamTable::declare(const ParamSpec& spec) {
  auto it = byName_.find(spec.name);
  if (it != byName_.end()) return sameDeclaration(specs_[it->second], spec) ? it->second : kNoParam;
  ParamId id = static_cast<ParamId>(specs_.size());
  specs_.push_back(spec);
  byName_.emplace(spec.name, id);
  return id;
}

ParamId ParamTable::find(const std::string& name) const {
  auto it = byName_.find(name);
  return it == byName_.end() ? kNoParam : it->second;
}

std::vector<std::string> ParamTable::names() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.name);
  return out;
}

void ParamTable::extend(const ParamTable& grown) {
  for (std::size_t i = specs_.size(); i < grown.specs_.size(); ++i) {
    specs_.push_back(grown.specs_[i]);
    byName_.emplace(specs_.back().name, static_cast<ParamId>(i));
  }
}

Parameters::Parameters(const ParamTable& table) { resize(table); }

void Parameters::resize(const ParamTable& table) {
  std::size_t old = values_.size();
  values_.resize(table.size());
  for (std::size_t i = old; i < values_.size(); ++i)
    values_[i] = table.spec(static_cast<ParamId>(i)).defaultValue;
}

}  // namespace libero
