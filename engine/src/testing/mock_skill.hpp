#pragma once
// The node a mock puts in place of a skill, and the registry wrapping that installs it.
#include <libero/definition.hpp>
#include <libero/registry.hpp>

#include "testing/scenario_data.hpp"

#include <memory>
#include <vector>

namespace libero::testing {

// The plugin named in the manifest of a skill kind made up for a mock (no plugin provides it).
inline constexpr const char* kScenarioMockPlugin = "scenario mock";

// A copy of `base` with the mocks installed:
//  - by skill name: the kind's factory is replaced (its manifest kept, so ports are checked as
//    for the real skill); a name no kind has gets a manifest whose ports are the attributes the
//    documents write on it (every one an untyped input), so trees can use skills that do not
//    exist yet;
//  - by path: every leaf kind's factory is wrapped to build the mock when the node's path
//    matches the pattern (checked once per instance, never per tick).
Registry makeMockRegistry(const Registry& base, const std::vector<std::shared_ptr<MockSpec>>& mocks,
                          const std::vector<Document>& documents);

}  // namespace libero::testing
