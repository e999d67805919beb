// Each expectation kind passes when its condition holds and fails, with expected and actual,
// when it does not.
#include <catch2/catch.hpp>

#include "unit/testing/scenario_support.hpp"

using namespace libero;
using namespace libero::testing;
using support::striker;

namespace {
const char* kAligned = "{self: [2.5, 0, 0], ball: [2.8, 0]}";
const char* kFar = "{self: [0, 0, 0], ball: [2, 0.5]}";

// The one failure of a run that must have failed exactly once.
Failure onlyFailure(const ScenarioResult& r) {
  INFO(r.str());
  REQUIRE(r.errors.empty());
  REQUIRE(r.failures.size() == 1);
  return r.failures.front();
}
}  // namespace

TEST_CASE("active: passes when a running node matches, fails with the active path",
          "[scenario][expect]") {
  CHECK(support::run(striker(kAligned, "  - {at: 0, active: \"*/PrecisionAttack/*\"}\n")).passed());
  auto f =
      onlyFailure(support::run(striker(kFar, "  - {at: 0.5, active: \"*/PrecisionAttack/*\"}\n")));
  CHECK(f.tick == 15);
  CHECK(f.expected == "active: */PrecisionAttack/*");
  CHECK(f.actual == "active path: StrikerMini/Play/Chase/ApproachBall");
  CHECK(f.activePath == "StrikerMini/Play/Chase/ApproachBall");
}

TEST_CASE("not_active and always: the first tick that breaks it fails", "[scenario][expect]") {
  CHECK(support::run(striker(kFar, "  - {always: {not_active: \"*/BallSearch\"}}\n")).passed());
  auto f =
      onlyFailure(support::run(striker(kFar, "  - {always: {not_active: \"*/ApproachBall\"}}\n")));
  CHECK(f.tick == 0);
  CHECK(f.expectation == "always: not active: */ApproachBall");
}

TEST_CASE("eventually fails at the end of its window", "[scenario][expect]") {
  auto f =
      onlyFailure(support::run(striker(kFar, "  - {eventually: {within: 0.5, motion: kick}}\n")));
  CHECK(f.tick == 15);
  CHECK(f.actual.rfind("walk to (", 0) == 0);
  CHECK_FALSE(f.recent.empty());
}

TEST_CASE("a failed eventually also shows what else its window held, each kind once",
          "[scenario][expect]") {
  // The aligned striker kicks until it loses the ball, then searches: the last tick alone hid
  // the kick.
  auto f =
      onlyFailure(support::run(striker(kAligned, "  - {eventually: {within: 1, motion: stand}}\n",
                                       "script:\n  - {at: 0.3, set: {ball_seen: false}}\n")));
  INFO(f.actual);
  CHECK_THAT(f.actual, Catch::Contains("(the window's last tick; before it: kick toward ") &&
                           Catch::Contains(" at 0 s"));
}

TEST_CASE("never fails at the first tick its condition holds", "[scenario][expect]") {
  auto f = onlyFailure(support::run(striker(kAligned, "  - {never: {motion: kick}}\n")));
  CHECK(f.tick == 0);
  CHECK(f.actual.rfind("kick toward", 0) == 0);
}

// The expected line once printed only the condition, so a failed never read as if the condition
// had been wanted ("expected: active: */Search").
TEST_CASE("the expected line says what the expectation's form wanted", "[scenario][expect]") {
  auto r =
      support::run(striker(kAligned, "  - {never: {within: 1, active: \"*/PrecisionAttack\"}}\n"));
  auto f = onlyFailure(r);
  CHECK(f.tick == 0);  // the tick where it held
  CHECK(f.expected == "never active: */PrecisionAttack");
  CHECK(r.str().find("\n    failed at tick 0 (t = 0.000 s)\n"
                     "    expected: never active: */PrecisionAttack\n"
                     "    actual:   active path: StrikerMini/Play/PrecisionAttack/Shoot\n") !=
        std::string::npos);
  CHECK(onlyFailure(support::run(striker(kAligned, "  - {never: {not_active: \"*/Chase\"}}\n")))
            .expected == "never not active: */Chase");
  // eventually fails at the end of its window: the line names the window, not that tick.
  CHECK(onlyFailure(support::run(striker(kFar, "  - {eventually: {within: 0.5, motion: kick}}\n")))
            .expected == "motion kick at some tick from 0 s to 0.5 s");
  CHECK(onlyFailure(support::run(striker(
                        kFar, "  - {eventually: {after: 0.2, within: 0.5, motion: kick}}\n")))
            .expected == "motion kick at some tick from 0.2 s to 0.5 s");
  CHECK(onlyFailure(support::run(striker(kFar, "  - {eventually: {after: 0.2, motion: kick}}\n")))
            .expected == "motion kick at some tick from 0.2 s to the end");
  CHECK(onlyFailure(support::run(striker(kFar, "  - {eventually: {after: 5, motion: kick}}\n")))
            .expected == "motion kick at some tick from 5 s to the end");
  // always, at and at_end fail at a tick where the condition had to hold: it is the line.
  CHECK(onlyFailure(support::run(striker(kFar, "  - {always: {not_active: \"*/ApproachBall\"}}\n")))
            .expected == "not active: */ApproachBall");
  CHECK(onlyFailure(support::run(striker(kFar, "  - {at: 0.2, motion: stand}\n"))).expected ==
        "motion stand");
  CHECK(onlyFailure(support::run(striker(kFar, "  - {at_end: {motion: kick}}\n"))).expected ==
        "motion kick");
}

TEST_CASE("kick: direction toward the goal within the tolerance", "[scenario][expect]") {
  // From (2.8, 0) the goal centre (4.5, 0) is straight ahead.
  CHECK(support::run(striker(kAligned, "  - {at: 0, kick: {direction: goal, tolerance_deg: 1}}\n"))
            .passed());
  auto f = onlyFailure(
      support::run(striker(kAligned, "  - {at: 0, kick: {direction: 30, tolerance_deg: 10}}\n")));
  CHECK(f.expected == "kick toward 30° ±10°");
  CHECK(f.actual.rfind("kick toward 0° at strength 0.8", 0) == 0);
  CHECK_FALSE(
      support::run(striker(kAligned, "  - {at: 0, kick: {direction: own_goal}}\n")).passed());
}

TEST_CASE("motion: walk, walk_to, stand and none", "[scenario][expect]") {
  CHECK(
      support::run(striker(kFar, "  - {always: {motion: walk}}\n  - {always: {motion: walk_to}}\n"))
          .passed());
  CHECK(support::run(striker("{self: [0, 0, 0]}", "  - {always: {motion: walk}}\n"))
            .passed());  // searching turns
  auto f = onlyFailure(support::run(striker(kFar, "  - {at: 0.2, motion: stand}\n")));
  CHECK(f.expected == "motion stand");
}

TEST_CASE("status: what the root returned at that tick", "[scenario][expect]") {
  const std::string pass =
      "scenario: t\nrun: {behavior: trees/pass_play.xml}\nticks: 2\nmocks:\n"
      "  - {skill: Pass, result: [SUCCESS]}\n  - {skill: Shoot}\nexpect:\n";
  CHECK(support::run(pass + "  - {at_tick: 0, status: success}\n").passed());
  auto f = onlyFailure(support::run(pass + "  - {at_end: {status: failure}}\n"));
  CHECK(f.actual == "root returned SUCCESS");
}

TEST_CASE("blackboard: an entry's value", "[scenario][expect]") {
  const std::string pass =
      "scenario: t\nrun: {behavior: trees/pass_play.xml}\nticks: 2\nmocks:\n"
      "  - {skill: Pass, result: [SUCCESS]}\n  - {skill: Shoot}\nexpect:\n";
  CHECK(
      support::run(pass + "  - {at_end: {blackboard: {key: play_done, is: \"yes\"}}}\n").passed());
  auto f = onlyFailure(
      support::run(pass + "  - {at_end: {blackboard: {key: play_done, is: \"no\"}}}\n"));
  CHECK(f.actual == "play_done = yes");
}

TEST_CASE("param: the composed value, with overrides and flags", "[scenario][expect]") {
  const std::string head =
      "scenario: t\nrun: {behavior: trees/striker_mini.xml, tactics: "
      "../../roles/tactics.yaml}\nticks: 2\n";
  const std::string body = std::string(support::kStrikerMocks) + "expect:\n";
  CHECK(support::run(head + "flags: {isDesperate: true}\n" + body +
                     "  - {at_end: {param: {name: walk.max_speed, is: 0.5}}}\n")
            .passed());
  CHECK(support::run(head + "params: {walk.max_speed: 0.3}\n" + body +
                     "  - {at_end: {param: {name: walk.max_speed, is: 0.3}}}\n")
            .passed());
  auto f = onlyFailure(
      support::run(head + body + "  - {at_end: {param: {name: walk.max_speed, is: 0.3}}}\n"));
  CHECK(f.actual == "walk.max_speed = 0.35");
}

TEST_CASE("state: the state machine's state when it ran that tick", "[scenario][expect]") {
  const std::string text =
      "scenario: t\nrun: {behavior: ../../trees/nao2012_goalie.xml}\nduration: 3\nmocks:\n"
      "  - {skill: Penalized, result: [FAILURE]}\n  - {skill: Fallen, result: [FAILURE]}\n"
      "  - {skill: Stand, result: [RUNNING]}\n  - {skill: ScanForBall, result: [RUNNING]}\n"
      "  - {skill: WalkToPose, result: [RUNNING]}\n  - {skill: LookAtBall, result: [RUNNING]}\n"
      "  - {skill: Stop}\n  - {skill: CheckAndStandUp}\nexpect:\n";
  CHECK(support::run(text + "  - {at: 1, state: {machine: Goalie, is: initial}}\n  - {at: 2.5, "
                            "state: {machine: Goalie, is: badPos}}\n")
            .passed());
  auto f = onlyFailure(support::run(text + "  - {at: 1, state: {machine: Goalie, is: goodPos}}\n"));
  CHECK(f.actual == "Goalie in state initial");
}

TEST_CASE("intention: an arbitrator's current option", "[scenario][expect]") {
  const std::string text =
      "scenario: t\nrun: {behavior: trees/paper_attacker.xml}\nticks: 5\nmocks:\n"
      "  - {skill: HasBall, result: [FAILURE]}\n  - {skill: BallSeen, result: [SUCCESS]}\n"
      "  - {skill: GoodPassingPosition, result: [FAILURE]}\n  - {skill: DribbleAlongTouchline}\n"
      "  - {skill: TurnToMiddle}\n  - {skill: Kick}\n  - {skill: ApproachBall, result: [RUNNING]}\n"
      "  - {skill: Patrol, result: [RUNNING]}\nexpect:\n";
  CHECK(support::run(
            text + "  - {always: {intention: {arbitrator: AttackerStrategy, is: ApproachBall}}}\n")
            .passed());
  auto f = onlyFailure(support::run(
      text + "  - {at_end: {intention: {arbitrator: AttackerStrategy, is: Patrol}}}\n"));
  CHECK(f.actual == "AttackerStrategy intends ApproachBall");
}

TEST_CASE("mock: call counts, filtered by input values", "[scenario][expect]") {
  CHECK(support::run(
            striker(kAligned,
                    "  - {mock: Kick, called: \">= 1\"}\n  - {mock: SearchBall, called: 0}\n"))
            .passed());
  auto f = onlyFailure(support::run(striker(kFar, "  - {mock: ApproachBall, called: \"< 10\"}\n")));
  CHECK(f.actual.rfind("ApproachBall called 30 times", 0) == 0);
  CHECK(support::run(striker(kFar, "  - {mock: BallInRange, called: 30, with: {distance: 0.4}}\n"))
            .passed());
  CHECK(support::run(striker(kFar, "  - {mock: BallInRange, called: 0, with: {distance: 0.5}}\n"))
            .passed());
}

TEST_CASE("at: an expectation whose moment is after the run fails", "[scenario][expect]") {
  auto f = onlyFailure(support::run(striker(kFar, "  - {at: 5, motion: walk}\n")));
  CHECK(f.actual.find("the run ended first") != std::string::npos);
}

TEST_CASE("blackboard: a number compared with an operator", "[scenario][expect]") {
  // From (0, 0) the ball at (2, 0.5) is 2.06 m away.
  CHECK(support::run(striker(kFar, "  - {at: 0, blackboard: {key: ball_distance, is: \"> 2\"}}\n"))
            .passed());
  auto f = onlyFailure(
      support::run(striker(kFar, "  - {at: 0, blackboard: {key: ball_distance, is: \"< 1\"}}\n")));
  CHECK(f.expected == "ball_distance < 1");
  CHECK(f.actual.rfind("ball_distance = 2.06", 0) == 0);
}

// The goal falls only if the runner sends each tick's command to the simulator: before it did,
// the robot stood where it was placed and this failed.
TEST_CASE("goal: a goal on sim2d within the window", "[scenario][expect][sim2d]") {
  registerSim2dPhysics();
  const std::string text =
      "scenario: t\nrun: {behavior: trees/striker_mini.xml}\nphysics: sim2d\nseed: 3\nduration: "
      "20\n"
      "world: {number: 3, self: [1.5, 0.8, 0], ball: [2.5, 0], opponents: [[4.4, 1.2, 3.14]]}\n" +
      std::string(support::kStrikerMocks) + "expect:\n";
  CHECK(support::run(text + "  - {eventually: {within: 20, goal: scored}}\n").passed());
  auto f = onlyFailure(support::run(text + "  - {eventually: {within: 20, goal: conceded}}\n"));
  CHECK(f.actual.find("1 scored, 0 conceded") != std::string::npos);
}

TEST_CASE("sim2d: the tick's command moves the robot", "[scenario][sim2d]") {
  registerSim2dPhysics();
  // Walking behind a ball 1 m ahead brings the robot within 0.4 m of it.
  const std::string text =
      "scenario: t\nrun: {behavior: trees/striker_mini.xml}\nphysics: sim2d\nduration: 6\n"
      "world: {number: 3, self: [0, 0, 0], ball: [1, 0]}\n" +
      std::string(support::kStrikerMocks) + "expect:\n";
  CHECK(support::run(text + "  - {never: {within: 0.5, blackboard: {key: ball_distance, is: "
                            "\"< 0.4\"}}}\n  - {eventually: {within: 6, blackboard: {key: "
                            "ball_distance, is: \"< 0.4\"}}}\n")
            .passed());
}
