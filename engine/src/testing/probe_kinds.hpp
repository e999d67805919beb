#pragma once
// The kinds of expectation conditions, each parsed by its own file (probes_*.cpp);
// probe_parse.cpp finds the condition key of an expectation and hands it to one of these.
#include "testing/probe.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <memory>
#include <string>

namespace libero::testing {

// A number in reports: three significant digits.
inline std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// active, not_active, state, intention: which nodes run (probes_nodes.cpp).
std::unique_ptr<Probe> parseNodeProbe(const std::string& key, const YAML::Node& v,
                                      const std::string& file, Diagnostics& diag);
// motion, kick: the body command (probes_motion.cpp).
std::unique_ptr<Probe> parseMotionProbe(const std::string& key, const YAML::Node& v,
                                        const std::string& file, Diagnostics& diag);
// param, blackboard, status, goal: values of the run (probes_values.cpp).
std::unique_ptr<Probe> parseValueProbe(const std::string& key, const YAML::Node& v,
                                       const std::string& file, Diagnostics& diag);
// mock: NAME with `called` and `with` read from the expectation map (probes_mock.cpp).
std::unique_ptr<Probe> parseMockProbe(const YAML::Node& map, const YAML::Node& v,
                                      const std::string& file, Diagnostics& diag);

}  // namespace libero::testing
