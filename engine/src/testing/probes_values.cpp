// Conditions on values of the run: param (a composed parameter), blackboard (an entry),
// status (what the root returned), goal (scored or conceded on sim2d).
#include "testing/comparison.hpp"
#include "testing/probe_kinds.hpp"
#include "testing/scenario_data.hpp"
#include "testing/yaml_util.hpp"

#include <cmath>

namespace libero::testing {

namespace {

// --- param: {name, is, tolerance} ------------------------------------------------------------

class ParamProbe final : public Probe {
 public:
  ParamProbe(std::string name, std::string value, double tolerance, SourceLocation where,
             SourceLocation valueWhere)
      : name_(std::move(name)),
        text_(std::move(value)),
        tolerance_(tolerance),
        where_(std::move(where)),
        valueWhere_(std::move(valueWhere)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    id_ = d.paramTable.find(name_);
    if (id_ == kNoParam) {
      diag.error(where_, "no parameter '" + name_ + "' in what runs",
                 didYouMean(name_, d.paramTable.names()));
      return;
    }
    auto v = parseLiteral(d.paramTable.spec(id_).type, text_);
    if (!v)
      diag.error(valueWhere_, "'" + text_ + "' is not a " +
                                  std::string(toString(d.paramTable.spec(id_).type)) + " for " +
                                  name_);
    else
      value_ = *v;
  }
  bool holds(const Observation& o) const override {
    const Value& v = o.agent->parameters().value(id_);
    if (auto* d = std::get_if<double>(&v))
      return std::abs(*d - std::get<double>(value_)) <= tolerance_;
    return v == value_;
  }
  std::string expected() const override { return name_ + " = " + text_; }
  std::string actual(const Observation& o) const override {
    return name_ + " = " + formatValue(o.agent->parameters().value(id_));
  }

 private:
  std::string name_, text_;
  double tolerance_;
  SourceLocation where_, valueWhere_;
  ParamId id_ = kNoParam;
  Value value_;
};

// --- blackboard: {key, is} -------------------------------------------------------------------

class BlackboardProbe final : public Probe {
 public:
  BlackboardProbe(std::string key, std::string value, SourceLocation where)
      : key_(std::move(key)), text_(std::move(value)), where_(std::move(where)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    slot_ = d.schema.find(key_);
    if (slot_ == kNoSlot) {
      diag.error(where_, "no blackboard entry '" + key_ + "' in what runs",
                 didYouMean(key_, d.schema.keys()));
      return;
    }
    ValueType t = d.schema.info(slot_).type;
    if (startsWithOperator(text_)) {
      // A comparison of a number: `is: "> 0.2"`.
      const ValueType numeric = t == ValueType::Int ? ValueType::Int : ValueType::Double;
      compare_ = parseComparison(text_, numeric);
      if (!compare_ || (t != ValueType::Double && t != ValueType::Int && t != ValueType::Any))
        diag.error(where_, "'" + text_ + "' compares a number, but " + key_ + " is a " +
                               std::string(toString(t)) + " (operators == != >= <= > <)");
      return;
    }
    if (t != ValueType::Any) {
      auto v = parseLiteral(t, text_);
      if (!v)
        diag.error(where_, "'" + text_ + "' is not a " + std::string(toString(t)) + " for " + key_);
      else
        value_ = *v;
    }
  }
  bool holds(const Observation& o) const override {
    const Value v = o.agent->blackboard().value(slot_);
    if (compare_) {
      if (const auto* d = std::get_if<double>(&v)) return compare_->test(*d);
      if (const auto* n = std::get_if<std::int64_t>(&v))
        return compare_->test(static_cast<double>(*n));
      return false;  // not written yet, or not a number
    }
    if (std::holds_alternative<std::monostate>(value_)) return formatValue(v) == text_;
    if (auto* d = std::get_if<double>(&v)) return std::abs(*d - std::get<double>(value_)) <= 1e-9;
    return v == value_;
  }
  std::string expected() const override {
    return compare_ ? key_ + " " + compare_->str() : key_ + " = " + text_;
  }
  std::string actual(const Observation& o) const override {
    const Value v = o.agent->blackboard().value(slot_);
    return key_ + " = " +
           (std::holds_alternative<std::monostate>(v) ? std::string("(never written)")
                                                      : formatValue(v));
  }

 private:
  std::string key_, text_;
  SourceLocation where_;
  SlotId slot_ = kNoSlot;
  Value value_;
  std::optional<Comparison> compare_;
};

// --- status: success | failure | running -----------------------------------------------------

class StatusProbe final : public Probe {
 public:
  explicit StatusProbe(Status s) : status_(s) {}
  bool holds(const Observation& o) const override { return o.status == status_; }
  std::string expected() const override { return "root returns " + std::string(toString(status_)); }
  std::string actual(const Observation& o) const override {
    return "root returned " + std::string(toString(o.status));
  }

 private:
  Status status_;
};

// --- goal: scored | conceded ------------------------------------------------------------------

class GoalProbe final : public Probe {
 public:
  explicit GoalProbe(bool scored) : scored_(scored) {}
  bool holds(const Observation& o) const override { return (scored_ ? o.scored : o.conceded) > 0; }
  std::string expected() const override { return scored_ ? "a goal scored" : "a goal conceded"; }
  std::string actual(const Observation& o) const override {
    return std::to_string(o.scored) + " scored, " + std::to_string(o.conceded) +
           " conceded; ball at (" + shortNumber(o.world->ballField.x()) + ", " +
           shortNumber(o.world->ballField.y()) + ")";
  }

 private:
  bool scored_;
};

}  // namespace

std::unique_ptr<Probe> parseValueProbe(const std::string& key, const YAML::Node& v,
                                       const std::string& file, Diagnostics& diag) {
  const SourceLocation where = at(file, v);
  if (key == "param" || key == "blackboard") {
    const char* nameKey = key == "param" ? "name" : "key";
    std::vector<std::string> keys{nameKey, "is"};
    if (key == "param") keys.push_back("tolerance");
    if (!v.IsMap() || !checkKeys(v, keys, file, key, diag) || !v[nameKey] || !v["is"]) {
      diag.error(where, key + " is a map {" + nameKey + ": NAME, is: VALUE}");
      return nullptr;
    }
    auto n = text(v[nameKey], file, nameKey, diag);
    auto value = literalText(v["is"]);
    if (!n || !value) {
      if (!value) diag.error(at(file, v["is"]), "'is' must be a scalar, [x, y] or [x, y, theta]");
      return nullptr;
    }
    if (key == "blackboard")
      return std::make_unique<BlackboardProbe>(*n, *value, at(file, v[nameKey]));
    double tol = 1e-9;
    if (v["tolerance"]) {
      auto t = number(v["tolerance"], file, "tolerance", diag);
      if (!t) return nullptr;
      tol = *t;
    }
    return std::make_unique<ParamProbe>(*n, *value, tol, at(file, v[nameKey]), at(file, v["is"]));
  }
  if (key == "status") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    if (*t == "success") return std::make_unique<StatusProbe>(Status::Success);
    if (*t == "failure") return std::make_unique<StatusProbe>(Status::Failure);
    if (*t == "running") return std::make_unique<StatusProbe>(Status::Running);
    diag.error(where, "status is success, failure or running",
               didYouMean(*t, {"success", "failure", "running"}));
    return nullptr;
  }
  if (key == "goal") {
    auto t = text(v, file, key, diag);
    if (!t) return nullptr;
    if (*t == "scored" || *t == "conceded") return std::make_unique<GoalProbe>(*t == "scored");
    diag.error(where, "goal is scored (by the tested robot's team) or conceded",
               didYouMean(*t, {"scored", "conceded"}));
    return nullptr;
  }
  return nullptr;
}

}  // namespace libero::testing
