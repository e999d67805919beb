// The mock condition: how often a mock was called so far, optionally only the calls with
// given input values.
#include "testing/comparison.hpp"
#include "testing/probe_kinds.hpp"
#include "testing/scenario_data.hpp"
#include "testing/yaml_util.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace libero::testing {

namespace {

// --- mock: NAME, called: ">= 1", with: {port: value} ------------------------------------------

class MockProbe final : public Probe {
 public:
  MockProbe(std::string mock, Comparison count, std::map<std::string, std::string> with,
            SourceLocation where)
      : mock_(std::move(mock)), count_(count), with_(std::move(with)), where_(std::move(where)) {}
  void resolve(const ScenarioData& d, const Behavior&, Diagnostics& diag) override {
    std::vector<std::string> labels;
    for (const auto& m : d.mocks) {
      labels.push_back(m->label);
      if (m->label == mock_) return;
    }
    diag.error(where_, "no mock '" + mock_ + "' in this scenario", didYouMean(mock_, labels));
  }
  int calls(const Observation& o) const {
    auto it = o.calls->find(mock_);
    if (it == o.calls->end()) return 0;
    int n = 0;
    for (const auto& c : it->second) {
      bool ok = true;
      for (const auto& [port, value] : with_) {
        auto v = c.inputs.find(port);
        if (v == c.inputs.end() || v->second != value) ok = false;
      }
      n += ok;
    }
    return n;
  }
  bool holds(const Observation& o) const override { return count_.test(calls(o)); }
  std::string expected() const override {
    std::string w;
    for (const auto& [p, v] : with_) w += (w.empty() ? " with " : ", ") + p + " = " + v;
    return mock_ + " called " + count_.str() + " times" + w;
  }
  std::string actual(const Observation& o) const override {
    std::string s = mock_ + " called " + std::to_string(calls(o)) + " times";
    auto it = o.calls->find(mock_);
    if (it != o.calls->end() && !it->second.empty()) {
      s += "; last call at tick " + std::to_string(it->second.back().tick) + ":";
      for (const auto& [p, v] : it->second.back().inputs) s += " " + p + "=" + v;
    }
    return s;
  }

 private:
  std::string mock_;
  Comparison count_;
  std::map<std::string, std::string> with_;
  SourceLocation where_;
};

std::optional<Comparison> parseCount(const YAML::Node& n, const std::string& file,
                                     Diagnostics& diag) {
  if (n.IsScalar())
    if (auto c = parseComparison(n.Scalar(), ValueType::Int)) return c;
  diag.error(at(file, n),
             "'called' must be a count such as 2 or \">= 1\" (operators == >= <= > < !=)");
  return std::nullopt;
}

}  // namespace

std::unique_ptr<Probe> parseMockProbe(const YAML::Node& map, const YAML::Node& v,
                                      const std::string& file, Diagnostics& diag) {
  const SourceLocation where = at(file, v);
  auto name = text(v, file, "mock", diag);
  if (!name) return nullptr;
  Comparison count;
  count.op = ">=";
  count.value = 1;
  if (map["called"]) {
    auto c = parseCount(map["called"], file, diag);
    if (!c) return nullptr;
    count = *c;
  }
  std::map<std::string, std::string> with;
  if (map["with"]) {
    if (!map["with"].IsMap()) {
      diag.error(at(file, map["with"]), "'with' maps input ports to values");
      return nullptr;
    }
    for (const auto& kv : map["with"]) {
      auto t = literalText(kv.second);
      if (!t) {
        diag.error(at(file, kv.second), "a port value is a scalar, [x, y] or [x, y, theta]");
        return nullptr;
      }
      with[kv.first.Scalar()] = *t;
    }
  }
  return std::make_unique<MockProbe>(*name, count, std::move(with), where);
}

}  // namespace libero::testing
