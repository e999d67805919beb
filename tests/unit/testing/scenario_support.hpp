#pragma once
// Scenario tests parse scenario text as if it were a file in tests/tactics/, so that it can
// use the small trees shipped there (trees/striker_mini.xml, trees/pass_play.xml).
#include <libero/scenario.hpp>

#include <memory>
#include <string>

namespace libero::testing::support {

inline std::string tacticsFile(const std::string& name) {
  return std::string(LIBERO_SOURCE_DIR) + "/tests/tactics/" + name;
}

inline std::unique_ptr<Scenario> parse(const std::string& text, Diagnostics& diag,
                                       const std::string& name = "test.yaml") {
  return Scenario::parse(text, tacticsFile(name), diag);
}

// Runs text that must load; the result of its one run.
inline ScenarioResult run(const std::string& text) {
  Diagnostics diag;
  auto s = parse(text, diag);
  if (!s) {
    ScenarioResult r;
    r.errors = diag;
    return r;
  }
  return s->run();
}

// The striker_mini mocks: BallInRange/BallSeen from the world, Kick kicks at the goal.
inline const char* kStrikerMocks = R"(
mocks:
  - {skill: BallInRange, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: Kick, result: [RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: ApproachBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: SearchBall, result: [RUNNING], motion: {velocity: [0, 0, 0.8]}}
)";

inline std::string striker(const std::string& world, const std::string& expect,
                           const std::string& extra = {}) {
  return "scenario: t\nrun: {behavior: trees/striker_mini.xml}\nduration: 1\n" + extra +
         "world: " + world + "\n" + kStrikerMocks + "expect:\n" + expect;
}

}  // namespace libero::testing::support
