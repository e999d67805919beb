// Mocks by skill name, by node path wildcard, with Lua results and motions; calls recorded
// with their inputs. Runs are deterministic. JUnit output.
#include <catch2/catch.hpp>

#include "testing/glob.hpp"
#include "unit/testing/scenario_support.hpp"

#include <sstream>

using namespace libero;
using namespace libero::testing;

namespace {
const std::string kPass = "scenario: pass\nrun: {behavior: trees/pass_play.xml}\nticks: 6\n";
}

TEST_CASE("wildcards: * crosses slashes, ? is one character", "[scenario][glob]") {
  CHECK(globMatch("*/BallSearch", "Striker/Play/BallSearch"));
  CHECK(globMatch("*/Chase/*", "StrikerMini/Play/Chase/ApproachBall"));
  CHECK_FALSE(globMatch("*/Chase/*", "StrikerMini/Play/Chase"));
  CHECK(globMatch("A?C", "ABC"));
  CHECK_FALSE(globMatch("A?C", "AC"));
  CHECK(globMatch("*", ""));
}

TEST_CASE("a name mock returns its statuses per activation, the last repeating",
          "[scenario][mock]") {
  auto r = support::run(
      kPass +
      "mocks:\n  - {skill: Pass, result: [RUNNING, RUNNING, SUCCESS]}\n  - {skill: Shoot}\n"
      "expect:\n  - {at_tick: 1, status: running}\n  - {at_tick: 2, status: success}\n"
      "  - {at_tick: 4, status: running}\n  - {at_tick: 5, status: success}\n");
  INFO(r.str());
  CHECK(r.passed());
  REQUIRE(r.calls["Pass"].size() == 6);
}

TEST_CASE("mock calls record the input ports' values", "[scenario][mock]") {
  auto r = support::run(
      kPass +
      "script:\n  - {tick: 0, set: {pass_target: [1.5, -2]}}\n"
      "mocks:\n  - {skill: Pass}\n  - {skill: Shoot}\nexpect:\n  - {status: success}\n");
  INFO(r.str());
  REQUIRE(r.calls["Pass"].size() == 6);
  const MockCall& c = r.calls["Pass"].front();
  CHECK(c.path == "PassPlay/Play/Deliver/RetryUntilSuccessful/Pass");
  CHECK(c.inputs.at("receiver") == "2");
  CHECK(c.inputs.at("target") == "1.5;-2");
  CHECK(r.calls["Shoot"].empty());
}

TEST_CASE("a path mock replaces every skill whose path matches", "[scenario][mock]") {
  auto r = support::run(
      kPass +
      "mocks:\n  - {path: \"*/Deliver/*\", result: [FAILURE]}\n  - {skill: "
      "Pass}\n  - {skill: Shoot}\n"
      "expect:\n  - {at_tick: 2, status: failure}\n  - {at_tick: 5, status: failure}\n");
  INFO(r.str());
  CHECK(r.passed());
  // One attempt per tick: three passes, then the shot, twice over.
  CHECK(r.calls["*/Deliver/*"].size() == 8);
  CHECK(r.calls["Pass"].empty());
}

TEST_CASE("a Lua mock reads its own clock, its ports and the blackboard", "[scenario][mock][lua]") {
  auto r = support::run(kPass +
                        "rate: 10\nmocks:\n"
                        "  - {skill: Pass, result: \"state_time >= 0.3 and receiver == 2 and "
                        "'success' or 'running'\"}\n"
                        "  - {skill: Shoot}\nexpect:\n  - {at_tick: 2, status: running}\n  - "
                        "{at_tick: 3, status: success}\n");
  INFO(r.str());
  CHECK(r.passed());
}

TEST_CASE("a Lua mock returning something else fails its node and is traced",
          "[scenario][mock][lua]") {
  auto r = support::run(
      kPass +
      "mocks:\n  - {skill: Pass, result: \"'maybe'\"}\n  - {skill: Shoot, result: [FAILURE]}\n"
      "expect:\n  - {at_end: {status: success}}\n");
  REQUIRE(r.failures.size() == 1);
  bool traced = false;
  for (const auto& e : r.failures[0].recent)
    traced |= e.find("returned 'maybe'") != std::string::npos;
  CHECK(traced);
}

TEST_CASE("the same scenario gives the same result every run", "[scenario][determinism]") {
  registerSim2dPhysics();
  Diagnostics diag;
  auto s = Scenario::load(support::tacticsFile("sim2d_striker_scores.yaml"), diag);
  INFO(diag.str());
  REQUIRE(s);
  auto a = s->run();
  auto b = s->run();
  auto c = runScenarioFile(support::tacticsFile("sim2d_striker_scores.yaml"));
  CHECK(a.passed());
  CHECK(a.str() == b.str());
  CHECK(a.str() == c.str());
  REQUIRE(a.calls["Kick"].size() == b.calls["Kick"].size());
  CHECK_FALSE(a.calls["Kick"].empty());  // it kicked: the comparison below compares something
  for (std::size_t i = 0; i < a.calls["Kick"].size(); ++i)
    CHECK(a.calls["Kick"][i].tick == c.calls["Kick"][i].tick);
}

TEST_CASE("JUnit XML has one testcase per scenario and the failure text", "[scenario][junit]") {
  auto pass = support::run(support::striker("{ball: [1, 0]}", "  - {status: running}\n"));
  auto fail = support::run(support::striker("{ball: [1, 0]}", "  - {status: success}\n"));
  ScenarioResult error;
  error.file = "broken.yaml";
  error.name = "broken <x>";
  error.errors.error({"broken.yaml", 2, 3}, "unknown key 'x'");
  std::ostringstream out;
  writeJUnit({pass, fail, error}, out);
  const std::string xml = out.str();
  CHECK(xml.find("<testsuite name=\"libero scenarios\" tests=\"3\" failures=\"1\" errors=\"1\"") !=
        std::string::npos);
  CHECK(xml.find("<testcase classname=\"" + pass.file + "\" name=\"t\"") != std::string::npos);
  CHECK(xml.find("<failure message=\"at the end: root returns SUCCESS\">") != std::string::npos);
  CHECK(xml.find("name=\"broken &lt;x&gt;\"") != std::string::npos);
  CHECK(xml.find("broken.yaml:2:3: error: unknown key &apos;x&apos;") == std::string::npos);
  CHECK(xml.find("broken.yaml:2:3: error: unknown key 'x'") != std::string::npos);
}

TEST_CASE("coverage lists what no tick reached", "[scenario][coverage]") {
  auto r =
      support::run(support::striker("{self: [0, 0, 0], ball: [2, 0]}", "  - {status: running}\n"));
  auto unreached = r.coverage.unreached();
  auto has = [&](const std::string& s) {
    for (const auto& u : unreached)
      if (u.find(s) != std::string::npos) return true;
    return false;
  };
  CHECK(has("node Kick"));
  CHECK(has("node SearchBall"));
  CHECK_FALSE(has("node ApproachBall"));
}

TEST_CASE("unreached items are listed by file, line and column as numbers",
          "[scenario][coverage]") {
  Coverage c;
  c.items = {"f.xml:17:11 node A", "f.xml:9:11 node B",  "f.xml:44:24 node C",
             "f.xml:44:7 node D",  "e.xml:100:1 node E", "f.xml:9:2 node F"};
  c.reached = {"f.xml:44:24 node C"};
  CHECK(c.unreached() == std::vector<std::string>{"e.xml:100:1 node E", "f.xml:9:2 node F",
                                                  "f.xml:9:11 node B", "f.xml:17:11 node A",
                                                  "f.xml:44:7 node D"});
}
