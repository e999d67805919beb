// Reads `expect:` of a scenario file: each expectation's time qualifier and its condition.
#include "testing/probe.hpp"
#include "testing/scenario_read.hpp"
#include "testing/yaml_util.hpp"

namespace libero::testing {

void readExpectations(const YAML::Node& n, const std::string& file, ScenarioData& d,
                      Diagnostics& diag) {
  if (!n.IsSequence()) {
    diag.error(at(file, n), "expect is a list of expectations");
    return;
  }
  for (const auto& e : n) {
    Expectation x;
    x.where = at(file, e);
    if (!e.IsMap()) {
      diag.error(x.where,
                 "an expectation is a map such as {eventually: {within: 3, active: \"*/Kick\"}}");
      continue;
    }
    static const std::vector<std::string> windows{"eventually", "always", "never"};
    std::string temporal;
    for (const char* k : {"at", "at_tick", "at_end", "eventually", "always", "never"})
      if (e[k]) temporal = temporal.empty() ? k : "*";
    if (temporal == "*") {
      diag.error(x.where,
                 "an expectation has one of at, at_tick, at_end, eventually, always, never");
      continue;
    }
    if (temporal == "at" || temporal == "at_tick") {
      auto v = number(e[temporal], file, temporal, diag);
      if (!v) continue;
      x.when = When::At;
      if (temporal == "at")
        x.at = *v;
      else
        x.atTick = static_cast<int>(*v);
      x.probe = parseProbe(e, file, {temporal}, diag);
    } else if (temporal.empty()) {
      x.when = When::AtEnd;
      // The window keys are allowed too, for the did-you-mean of a misspelt one (`eventualy`).
      x.probe =
          parseProbe(e, file, {"at", "at_tick", "at_end", "eventually", "always", "never"}, diag);
    } else if (temporal == "at_end") {
      x.when = When::AtEnd;
      x.probe = parseProbe(e[temporal], file, {}, diag);
      checkKeys(e, {"at_end"}, file, "an at_end expectation", diag);
    } else {
      x.when = temporal == "eventually" ? When::Eventually
               : temporal == "always"   ? When::Always
                                        : When::Never;
      const YAML::Node body = e[temporal];
      checkKeys(e, {temporal}, file, "an expectation", diag);
      if (body.IsMap()) {
        if (body["within"])
          if (auto v = number(body["within"], file, "within", diag)) x.until = *v;
        if (body["after"])
          if (auto v = number(body["after"], file, "after", diag)) x.from = *v;
      }
      x.probe = parseProbe(body, file, {"within", "after"}, diag);
    }
    if (x.probe) d.expectations.push_back(std::move(x));
  }
}

}  // namespace libero::testing
