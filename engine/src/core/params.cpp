#include <libero/params.hpp>

namespace libero {

ParamId ParamTable::declare(const ParamSpec& spec) {
  auto it = byName_.find(spec.name);
  if (it != byName_.end()) return specs_[it->second].type == spec.type ? it->second : kNoParam;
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

Parameters::Parameters(const ParamTable& table) { resize(table); }

void Parameters::resize(const ParamTable& table) {
  std::size_t old = values_.size();
  values_.resize(table.size());
  for (std::size_t i = old; i < values_.size(); ++i) values_[i] = table.spec(static_cast<ParamId>(i)).defaultValue;
}

}  // namespace libero
