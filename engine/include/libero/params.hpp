#pragma once
#include <libero/types.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace libero {

// A parameter a skill reads, declared in its manifest. Ranges apply to Int and Double.
struct ParamSpec {
  std::string name;  // dotted, e.g. "striker.shoot_range"
  ValueType type = ValueType::Double;
  Value defaultValue;
  double min = -1e300, max = 1e300;
  std::string unit;  // "m", "m/s", "rad", "s", "" for none
  std::string description;
};

// Type, default, range and unit agree (descriptions may differ).
bool sameDeclaration(const ParamSpec& a, const ParamSpec& b);

// For messages: "[0, 0.5] m/s"; "double default 0.3 in [0, 0.5] m/s".
std::string describeRange(const ParamSpec& s);
std::string describeDeclaration(const ParamSpec& s);

using ParamId = std::uint32_t;
inline constexpr ParamId kNoParam = ~ParamId{0};

// Every parameter known to a program, by id. Built once with the program.
class ParamTable {
 public:
  // Adds a spec or returns the id of the same declaration (sameDeclaration); kNoParam if the
  // name is declared differently.
  ParamId declare(const ParamSpec& spec);
  ParamId find(const std::string& name) const;
  const ParamSpec& spec(ParamId id) const { return specs_[id]; }
  std::size_t size() const { return specs_.size(); }
  std::vector<std::string> names() const;
  // Hot reload: becomes `grown`, a copy of this table that a build extended (declarations are
  // never changed, only added), by copying only the new ones.
  void extend(const ParamTable& grown);

 private:
  std::vector<ParamSpec> specs_;
  std::unordered_map<std::string, ParamId> byName_;
};

// The composed values a robot's skills read this tick (layers: defaults, role, tuners,
// overrides; see docs/parameters.md). Indexed by ParamId; no lookup at tick time.
class Parameters {
 public:
  Parameters() = default;
  explicit Parameters(const ParamTable& table);
  const Value& value(ParamId id) const { return values_[id]; }
  template <class T>
  const T& get(ParamId id) const {
    return std::get<T>(values_[id]);
  }
  void set(ParamId id, const Value& v) { values_[id] = v; }
  std::size_t size() const { return values_.size(); }
  void resize(const ParamTable& table);  // after the table grew; new entries get their default

 private:
  std::vector<Value> values_;
};

}  // namespace libero
