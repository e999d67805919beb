// Every class of scenario load error: reported before anything runs, with file:line:col.
#include <catch2/catch.hpp>

#include "unit/testing/scenario_support.hpp"

using namespace libero;
using namespace libero::testing;

namespace {
// The first diagnostic as "file:line:col: error: message (hint)", file name only.
std::string firstError(const std::string& text) {
  Diagnostics diag;
  auto s = support::parse(text, diag);
  REQUIRE_FALSE(s);
  REQUIRE_FALSE(diag.empty());
  std::string e = diag.items().front().str();
  auto slash = e.rfind('/', e.find(':'));
  return slash == std::string::npos ? e : e.substr(slash + 1);
}

// Every diagnostic, in the order reported, as firstError() prints it.
std::vector<std::string> allErrors(const std::string& text) {
  Diagnostics diag;
  auto s = support::parse(text, diag);
  REQUIRE_FALSE(s);
  std::vector<std::string> out;
  for (const auto& d : diag.items()) {
    std::string e = d.str();
    auto slash = e.rfind('/', e.find(':'));
    out.push_back(slash == std::string::npos ? e : e.substr(slash + 1));
  }
  return out;
}
}  // namespace

TEST_CASE("malformed YAML is reported at its 1-based line and column", "[scenario][errors]") {
  auto e = firstError("scenario: x\nrun: {behavior: a.xml\n");
  CHECK(e.rfind("test.yaml:3:", 0) == 0);
  CHECK(e.find("malformed YAML") != std::string::npos);
}

TEST_CASE("an unknown top-level key is an error with did-you-mean", "[scenario][errors]") {
  auto e = firstError(support::striker("{ball: [1, 0]}", "  - {status: running}\n", "expct: []\n"));
  CHECK(e.rfind("test.yaml:4:1: error: unknown key 'expct' in a scenario", 0) == 0);
  CHECK(e.find("did you mean 'expect'?") != std::string::npos);
}

// The unknown key once stopped the load before the names were resolved, so a typo in a key hid
// every misspelt name of the scenario.
TEST_CASE("an unknown top-level key does not hide the scenario's other errors",
          "[scenario][errors]") {
  auto text = support::striker(
      "{ball: [1, 0]}", "  - {at: 0.5, active: \"*/PrecisionAtack\"}\n  - {mock: Kik, called: 1}\n",
      "duraton: 2\n");
  text.replace(text.find("mocks:\n") + 7, 0, "  - {skill: Dribble, result: [SUCCESS]}\n");
  CHECK(allErrors(text) ==
        std::vector<std::string>{
            "test.yaml:4:1: error: unknown key 'duraton' in a scenario (did you mean 'duration'?)",
            "test.yaml:8:13: error: no node 'Dribble' in what runs: the mock replaces nothing",
            "test.yaml:15:23: error: no node of StrikerMini matches '*/PrecisionAtack' (did you "
            "mean 'PrecisionAttack'?)",
            "test.yaml:16:12: error: no mock 'Kik' in this scenario (did you mean 'Kick'?)"});
}

TEST_CASE("a bad value or an unknown world key does not hide the scenario's other errors",
          "[scenario][errors]") {
  auto text = support::striker("{ball: [1, 0], bal: [2, 0], game_state: plying}",
                               "  - {at: 0.5, active: \"*/PrecisionAtack\"}\n"
                               "  - {eventualy: {within: 1, active: \"*/Shoot\"}}\n");
  const auto errors = allErrors(text);
  INFO(text);
  REQUIRE(errors.size() == 4);
  CHECK(errors[0].find("unknown key 'bal' in world (did you mean 'ball'?)") != std::string::npos);
  CHECK(errors[1].find("game_state is initial, ready, set, playing or finished (did you mean "
                       "'playing'?)") != std::string::npos);
  CHECK(errors[2].find("unknown key 'eventualy' in an expectation (did you mean 'eventually'?)") !=
        std::string::npos);
  CHECK(errors[3].find("'*/PrecisionAtack' (did you mean 'PrecisionAttack'?)") !=
        std::string::npos);
}

TEST_CASE("an unknown key inside an expectation names the expectation keys", "[scenario][errors]") {
  auto e = firstError(
      support::striker("{ball: [1, 0]}", "  - {eventually: {within: 1, activ: \"*/Shoot\"}}\n"));
  CHECK(e.find("unknown key 'activ' in an expectation") != std::string::npos);
  CHECK(e.find("did you mean 'active'?") != std::string::npos);
  CHECK(e.find("test.yaml:13:") == 0);
}

TEST_CASE("an active path pattern that matches no node is an error", "[scenario][errors]") {
  auto e = firstError(
      support::striker("{ball: [1, 0]}", "  - {at: 0.5, active: \"*/PrecisionAtack\"}\n"));
  CHECK(e.rfind("test.yaml:13:23: error: no node of StrikerMini matches '*/PrecisionAtack'", 0) ==
        0);
  CHECK(e.find("did you mean 'PrecisionAttack'?") != std::string::npos);
}

TEST_CASE("a state machine or state that does not exist is an error", "[scenario][errors]") {
  const std::string head =
      "scenario: t\nrun: {behavior: ../../trees/nao2012_goalie.xml}\nexpect:\n";
  const std::string mocks =
      "mocks:\n  - {skill: Penalized}\n  - {skill: Fallen}\n  - {skill: Stand}\n"
      "  - {skill: ScanForBall}\n  - {skill: WalkToPose}\n  - {skill: LookAtBall}\n"
      "  - {skill: Stop}\n  - {skill: CheckAndStandUp}\n";
  auto e = firstError(head + "  - {at_end: {state: {machine: Goalie, is: goodPoss}}}\n" + mocks);
  CHECK(e.rfind("test.yaml:4:44: error: state machine 'Goalie' has no state 'goodPoss'", 0) == 0);
  CHECK(e.find("did you mean 'goodPos'?") != std::string::npos);
  e = firstError(head + "  - {at_end: {state: {machine: Keeper, is: goodPos}}}\n" + mocks);
  CHECK(e.find("no state machine 'Keeper'") != std::string::npos);
}

TEST_CASE("an arbitrator option that does not exist is an error", "[scenario][errors]") {
  auto e = firstError(
      "scenario: t\nrun: {behavior: trees/paper_attacker.xml}\nmocks:\n"
      "  - {skill: HasBall, result: [FAILURE]}\n  - {skill: BallSeen, result: [FAILURE]}\n"
      "  - {skill: GoodPassingPosition, result: [FAILURE]}\n  - {skill: DribbleAlongTouchline}\n"
      "  - {skill: TurnToMiddle}\n  - {skill: Kick}\n  - {skill: ApproachBall}\n  - {skill: "
      "Patrol}\n"
      "expect:\n  - {at_end: {intention: {arbitrator: AttackerStrategy, is: Patroll}}}\n");
  CHECK(e.find("test.yaml:13:") == 0);
  CHECK(e.find("arbitrator 'AttackerStrategy' has no option 'Patroll' (did you mean 'Patrol'?)") !=
        std::string::npos);
}

TEST_CASE("a path mock that matches no skill is an error", "[scenario][errors]") {
  auto text = support::striker("{ball: [1, 0]}", "  - {status: running}\n");
  text.replace(text.find("mocks:\n") + 7, 0, "  - {path: \"*/Nowhere/*\", result: [SUCCESS]}\n");
  auto e = firstError(text);
  CHECK(e.rfind("test.yaml:7:12: error: no skill's node path matches '*/Nowhere/*'", 0) == 0);
}

TEST_CASE("a name mock for a skill the behaviour does not use is an error", "[scenario][errors]") {
  auto text = support::striker("{ball: [1, 0]}", "  - {status: running}\n");
  text.replace(text.find("mocks:\n") + 7, 0, "  - {skill: Dribble, result: [SUCCESS]}\n");
  auto e = firstError(text);
  CHECK(e.rfind("test.yaml:7:13: error: no node 'Dribble' in what runs", 0) == 0);
}

TEST_CASE("a name mock for a misspelt skill suggests the skills that can be mocked",
          "[scenario][errors]") {
  auto withMock = [](const std::string& mock) {
    auto text = support::striker("{ball: [1, 0]}", "  - {status: running}\n");
    text.replace(text.find("mocks:\n") + 7, 0, "  - {skill: " + mock + "}\n");
    return text;
  };
  // A node of what runs ...
  CHECK(firstError(withMock("ApproachBal")) ==
        "test.yaml:7:13: error: no node 'ApproachBal' in what runs: the mock replaces nothing "
        "(did you mean 'ApproachBall'?)");
  // ... or a registered skill (here a built-in leaf) ...
  CHECK(firstError(withMock("AlwaysSucess")) ==
        "test.yaml:7:13: error: no node 'AlwaysSucess' in what runs: the mock replaces nothing "
        "(did you mean 'AlwaysSuccess'?)");
  // ... but not a control node, which is no skill.
  CHECK(firstError(withMock("ReactiveFalback")) ==
        "test.yaml:7:13: error: no node 'ReactiveFalback' in what runs: the mock replaces nothing");
}

TEST_CASE("a skill the behaviour uses without a plugin or mock is the builder's unknown node",
          "[scenario][errors]") {
  auto e = firstError(
      "scenario: t\nrun: {behavior: trees/striker_mini.xml}\nexpect:\n  - {status: running}\n");
  CHECK(e.find("striker_mini.xml:") == 0);
  CHECK(e.find("unknown node 'BallInRange'") != std::string::npos);
}

TEST_CASE("an unknown parameter, flag or mock name in an expectation is an error",
          "[scenario][errors]") {
  auto e = firstError(
      support::striker("{ball: [1, 0]}", "  - {at_end: {param: {name: walk.speed, is: 1}}}\n"));
  CHECK(e.find("no parameter 'walk.speed'") != std::string::npos);
  e = firstError(support::striker("{ball: [1, 0]}", "  - {mock: Kik, called: 1}\n"));
  CHECK(e.find("no mock 'Kik' in this scenario (did you mean 'Kick'?)") != std::string::npos);
  e = firstError(support::striker("{ball: [1, 0]}", "  - {status: running}\n",
                                  "flags: {isDesperate: true}\n"));
  CHECK(e.find("flag 'isDesperate' needs a tactics file") != std::string::npos);
}

TEST_CASE("a wrong value type names what was expected", "[scenario][errors]") {
  auto e = firstError(support::striker("{ball: [1]}", "  - {status: running}\n"));
  CHECK(e.find("ball must be [x, y] in metres") != std::string::npos);
  e = firstError(support::striker("{ball: [1, 0]}", "  - {mock: Kick, called: \"about 3\"}\n"));
  CHECK(e.find("'called' must be a count") != std::string::npos);
  e = firstError(support::striker("{ball: [1, 0]}", "  - {never: {motion: sprint}}\n"));
  CHECK(e.find("unknown motion 'sprint'") != std::string::npos);
  e = firstError(support::striker("{ball: [1, 0], team_ball: 2}", "  - {status: running}\n"));
  CHECK(e.find("team_ball must be [x, y] in metres") != std::string::npos);
}

TEST_CASE("a blackboard comparison on an entry that is not a number is an error",
          "[scenario][errors]") {
  auto e = firstError(support::striker(
      "{ball: [1, 0]}", "  - {at_end: {blackboard: {key: game_state, is: \"> 2\"}}}\n"));
  CHECK(e.find("test.yaml:13:") == 0);
  CHECK(e.find("'> 2' compares a number, but game_state is a string") != std::string::npos);
}

TEST_CASE("a Lua mock expression with an unknown name is an error", "[scenario][errors][lua]") {
  auto text = support::striker("{ball: [1, 0]}", "  - {status: running}\n");
  text.replace(text.find("result: \"ball_seen"), 18, "result: \"bal_seen");
  auto e = firstError(text);
  CHECK(e.find("unknown name 'bal_seen' in mock expression (did you mean 'ball_seen'?)") !=
        std::string::npos);
}

TEST_CASE("a file the run names that does not exist is an error where it is named",
          "[scenario][errors]") {
  auto e = firstError("scenario: t\nrun: {behavior: no_such_dir/tree.xml}\nexpect: []\n");
  CHECK(e.rfind("test.yaml:2:17: error: behavior file 'no_such_dir/tree.xml' does not exist", 0) ==
        0);
  e = firstError(
      "scenario: t\nrun:\n  behavior: [trees/striker_mini.xml, lib/gone.yaml]\n"
      "expect: []\n");
  CHECK(e.rfind("test.yaml:3:38: error: behavior file 'lib/gone.yaml' does not exist", 0) == 0);
  e = firstError("scenario: t\nrun: {role: roles/nobody.yaml}\nexpect: []\n");
  CHECK(e.rfind("test.yaml:2:13: error: role file 'roles/nobody.yaml' does not exist", 0) == 0);
}
