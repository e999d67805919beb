// Parses an expectation's condition: finds its one condition key and hands it to the parser
// of that kind (probe_kinds.hpp).
#include "testing/probe_kinds.hpp"
#include "testing/yaml_util.hpp"

#include <algorithm>

namespace libero::testing {

const std::vector<std::string>& probeKeys() {
  static const std::vector<std::string> k{"active", "not_active", "state", "intention",
                                          "motion", "kick",       "param", "blackboard",
                                          "status", "goal",       "mock"};
  return k;
}

std::unique_ptr<Probe> parseProbe(const YAML::Node& map, const std::string& file,
                                  const std::vector<std::string>& ignore, Diagnostics& diag) {
  if (!map.IsMap()) {
    diag.error(at(file, map), "an expectation condition is a map such as {active: \"*/Kick\"}");
    return nullptr;
  }
  std::vector<std::string> allowed = ignore;
  for (const auto& k : probeKeys()) allowed.push_back(k);
  allowed.push_back("called");
  allowed.push_back("with");
  if (!checkKeys(map, allowed, file, "an expectation", diag)) return nullptr;
  std::vector<std::pair<std::string, YAML::Node>> found;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(probeKeys().begin(), probeKeys().end(), key) != probeKeys().end())
      found.emplace_back(key, kv.second);
  }
  if (found.size() != 1) {
    std::string all;
    for (const auto& k : probeKeys()) all += " " + k;
    diag.error(at(file, map),
               found.empty() ? "the expectation names no condition"
                             : "an expectation checks one condition; write one expectation each",
               "conditions:" + all);
    return nullptr;
  }
  const std::string key = found[0].first;
  const YAML::Node v = found[0].second;
  if (key == "called" || key == "with") return nullptr;
  if (key == "active" || key == "not_active" || key == "state" || key == "intention")
    return parseNodeProbe(key, v, file, diag);
  if (key == "motion" || key == "kick") return parseMotionProbe(key, v, file, diag);
  if (key == "mock") return parseMockProbe(map, v, file, diag);
  return parseValueProbe(key, v, file, diag);
}

}  // namespace libero::testing
