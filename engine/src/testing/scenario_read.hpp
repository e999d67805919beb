#pragma once
// The parts of a scenario file, each read into ScenarioData by its own file (scenario_reader.cpp
// reads the top level and calls these). Each reports errors to diag and skips what is wrong.
#include "testing/scenario_data.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace libero::testing {

// world: the initial situation (scenario_read_world.cpp).
void readWorld(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag);
// script: the scripted changes of the world and blackboard (scenario_read_world.cpp).
void readScript(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag);
// mocks: the replaced skills (scenario_read_mocks.cpp).
void readMocks(const YAML::Node& n, const std::string& file, ScenarioData& d, Diagnostics& diag);
// expect: the expectations with their time qualifiers (scenario_read_expectations.cpp).
void readExpectations(const YAML::Node& n, const std::string& file, ScenarioData& d,
                      Diagnostics& diag);

}  // namespace libero::testing
