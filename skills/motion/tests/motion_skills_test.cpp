// The motion plugin's skills on sim2d (docs/skills.md).
#include <catch2/catch.hpp>
#include <libero_skills/geometry.hpp>
#include <plugin_check.hpp>
#include <skill_harness.hpp>

#include "src/motion_skills.hpp"

using namespace libero;
using libero::skills::registerMotionSkills;
using libero::skills::wrapAngle;
using libero::skills::test::SkillHarness;
using libero::skills::test::testConfig;

namespace {
const sim2d::RobotState& me(const SkillHarness& h) { return h.sim.state().robot(0, h.number - 1); }
}  // namespace

TEST_CASE("WalkToPose reaches the pose within the tolerances and the speed limits",
          "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load(R"(<WalkToPose target="1.0;1.0;1.57"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{-1.0, -0.5, 0});
  const Status s = h.runFor(20.0);
  REQUIRE(s == Status::Success);
  const Pose2 p = me(h).pose;
  CHECK(std::hypot(p.x - 1.0, p.y - 1.0) < 0.2);  // tolerance 0.1 + localisation error
  CHECK(std::abs(wrapAngle(p.theta - 1.57)) < 0.25);
  CHECK(h.maxCommandedSpeed <= 0.35 + 1e-9);
  CHECK(h.maxCommandedTurn <= 1.5 + 1e-9);
}

TEST_CASE("WalkToPose obeys walk.max_speed", "[skills][motion][params]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load(R"(<WalkToPose target="2.0;0;0"/>)"));
  h.setParam("walk.max_speed", 0.15);
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  for (int i = 0; i < 90; ++i) h.step();  // 3 s
  CHECK(h.maxCommandedSpeed <= 0.15 + 1e-9);
  CHECK(me(h).pose.x < 0.5);  // 3 s at 0.15 m/s
  CHECK(me(h).pose.x > 0.2);
}

TEST_CASE("SetVelocity commands its velocity and runs forever", "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load(R"(<SetVelocity vx="0.2" vy="0" omega="0.5"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  for (int i = 0; i < 60; ++i) CHECK(h.step() == Status::Running);
  CHECK(h.command.body == MotionCommand::Body::Velocity);
  CHECK(h.command.velocity.x() == Approx(0.2));
  CHECK(h.command.turnRate == Approx(0.5));
  CHECK(me(h).pose.theta > 0.5);  // turned about 1 rad in 2 s (acceleration-limited)
}

TEST_CASE("Turn faces the field heading and then succeeds", "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load(R"(<Turn angle="3.0"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  REQUIRE(h.runFor(10.0) == Status::Success);
  CHECK(std::abs(wrapAngle(me(h).pose.theta - 3.0)) < 0.25);
  CHECK(me(h).pose.position().norm() < 0.05);  // in place
}

TEST_CASE("Stop and Stand succeed at once with their command", "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load("<Stop/>"));
  h.clearField();
  CHECK(h.step() == Status::Success);
  CHECK(h.command.body == MotionCommand::Body::Velocity);
  CHECK(h.command.velocity.norm() == 0);
  SkillHarness g(registerMotionSkills);
  REQUIRE(g.load("<Stand/>"));
  g.clearField();
  CHECK(g.step() == Status::Success);
  CHECK(g.command.body == MotionCommand::Body::Special);
  CHECK(g.command.special == SpecialMotion::Stand);
}

TEST_CASE("ReactiveWalk goes around a robot on the straight line without touching it",
          "[skills][motion]") {
  int arrived = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SkillHarness h(registerMotionSkills, testConfig(1, 1), seed);
    REQUIRE(h.load(R"(<ReactiveWalk target="2.0;0"/>)"));
    h.clearField();
    h.sim.placeRobot(0, 0, Pose2{-2.0, 0, 0});
    h.sim.placeRobot(1, 0, Pose2{0.0, 0, 3.14});  // an opponent standing in the way
    double closest = 1e9;
    Status s = Status::Running;
    while (h.sim.time() < 40 && s == Status::Running) {
      s = h.step();
      closest = std::min(
          closest, (me(h).pose.position() - h.sim.state().robot(1, 0).pose.position()).norm());
    }
    INFO("seed " << seed << " closest " << closest);
    CHECK(closest > 0.3);  // two radii: never touched
    CHECK(h.sim.state().stats[0].collisions == 0);
    arrived += s == Status::Success;
  }
  CHECK(arrived == 5);
}

TEST_CASE("ReactiveWalk without obstacles walks straight to the target", "[skills][motion]") {
  SkillHarness h(registerMotionSkills, testConfig(1, 1));
  REQUIRE(h.load(R"(<ReactiveWalk target="1.0;0.5"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0.5, 0});
  double maxDeviation = 0;
  Status s = Status::Running;
  while (h.sim.time() < 20 && s == Status::Running) {
    s = h.step();
    maxDeviation = std::max(maxDeviation, std::abs(me(h).pose.y - 0.5));
  }
  CHECK(s == Status::Success);
  CHECK(maxDeviation < 0.15);
}

TEST_CASE("WalkToKickoff brings the goalkeeper into the goal and a field player into the own half",
          "[skills][motion]") {
  for (int number : {1, 3}) {
    sim2d::SimConfig config = testConfig(3, 1);
    config.game.readyDuration = 100;  // no Set before the robot arrives
    SkillHarness h(registerMotionSkills, config);
    h.number = number;
    REQUIRE(h.load("<WalkToKickoff/>"));
    h.clearField();
    h.sim.setGameState(sim2d::GameState::Ready);
    h.sim.placeRobot(0, number - 1, Pose2{-1.5, -2.5, 1.57});
    REQUIRE(h.runFor(30.0) == Status::Success);
    const Pose2 p = me(h).pose;
    const Pose2 expected = h.sim.kickoffPose(0, number - 1, 1);  // the sim's own pose for us
    INFO("number " << number);
    CHECK(std::hypot(p.x - expected.x, p.y - expected.y) < 0.25);
    CHECK(p.x < 0);
    if (number == 1) CHECK(p.x < -3.9);
  }
}

TEST_CASE("LookAtBall turns the head toward the ball", "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load("<LookAtBall/>"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(1.0, 0.4));  // 0.38 rad to the left: in view
  for (int i = 0; i < 20; ++i) CHECK(h.step() == Status::Running);
  CHECK(h.command.headSet);
  CHECK(h.command.headYaw == Approx(std::atan2(0.4, 1.0)).margin(0.1));
}

TEST_CASE("ScanForBall finds a ball behind the robot", "[skills][motion]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SkillHarness h(registerMotionSkills, testConfig(1, 1), seed);
    REQUIRE(h.load("<ScanForBall/>"));
    h.clearField();
    h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
    h.sim.placeBall(Vec2(-2.0, 0.3));
    REQUIRE(h.runFor(15.0) == Status::Success);
    CHECK(h.world.ballSeen);
  }
}

TEST_CASE("CheckAndStandUp gets a knocked-down robot up and then succeeds", "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load("<CheckAndStandUp/>"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  CHECK(h.step() == Status::Success);  // standing: nothing to do
  CHECK(h.command.body == MotionCommand::Body::None);
  h.sim.knockDown(0, 0);
  h.sim.step();
  CHECK(h.step() == Status::Running);
  CHECK(h.command.special == SpecialMotion::GetUp);
  REQUIRE(h.runFor(10.0) == Status::Success);
  CHECK_FALSE(me(h).fallen);
}

TEST_CASE(
    "CheckAndStandUp guards a ReactiveSequence: the walk stops while fallen and resumes after",
    "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(
      h.load(R"(<ReactiveSequence><CheckAndStandUp/><SetVelocity vx="0.2"/></ReactiveSequence>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  for (int i = 0; i < 10; ++i) h.step();
  CHECK(h.command.body == MotionCommand::Body::Velocity);
  h.sim.knockDown(0, 0);
  h.sim.step();
  CHECK(h.step() == Status::Running);
  CHECK(h.command.body == MotionCommand::Body::Special);  // GetUp only, the walk was halted
  int ticks = 0;
  while (me(h).fallen && ticks++ < 300) h.step();
  CHECK_FALSE(me(h).fallen);
  h.step();
  CHECK(h.command.body == MotionCommand::Body::Velocity);
  CHECK(h.command.velocity.x() == Approx(0.2));
}

TEST_CASE("Motion skills fail with a clear error when there is no world model",
          "[skills][motion]") {
  SkillHarness h(registerMotionSkills);
  REQUIRE(h.load(R"(<WalkToPose target="1;1;0"/>)"));
  CHECK(h.tickWithoutWorld() == Status::Failure);
  REQUIRE(h.errors.size() == 1);
  CHECK_THAT(h.errors[0], Catch::Contains("no world model"));
}

TEST_CASE("The motion plugin loads and lists its skills, ports and parameters",
          "[skills][motion][plugin]") {
  const std::vector<std::string> walk{"walk.max_speed", "walk.max_turn", "walk.position_tolerance",
                                      "walk.angle_tolerance"};
  libero::skills::test::checkPluginManifests(
      "motion",
      {{"WalkToPose", {"target"}, walk},
       {"SetVelocity", {"vx", "vy", "omega"}, {}},
       {"Turn", {"angle"}, {"walk.max_turn", "walk.angle_tolerance"}},
       {"Stop", {}, {}},
       {"Stand", {}, {}},
       {"ReactiveWalk",
        {"target"},
        {"walk.max_speed", "walk.max_turn", "walk.position_tolerance", "walk.repel_radius",
         "walk.repel_gain", "walk.smoothing", "walk.obstacle_memory"}},
       {"WalkToKickoff", {}, walk},
       {"LookAtBall", {}, {"head.max_yaw", "ball.known_age"}},
       {"ScanForBall", {}, {"head.scan_yaw", "head.scan_speed", "scan.turn_speed"}},
       {"CheckAndStandUp", {}, {}}});
}
