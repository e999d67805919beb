// The ball plugin's skills on sim2d (docs/skills.md).
#include <catch2/catch.hpp>
#include <libero_skills/geometry.hpp>
#include <plugin_check.hpp>
#include <skill_harness.hpp>

#include "src/ball_skills.hpp"

using namespace libero;
using libero::skills::registerBallSkills;
using libero::skills::toRobotFrame;
using libero::skills::wrapAngle;
using libero::skills::test::SkillHarness;
using libero::skills::test::testConfig;

namespace {
const sim2d::RobotState& me(const SkillHarness& h) { return h.sim.state().robot(0, h.number - 1); }
Vec2 ballTrue(const SkillHarness& h) { return h.sim.state().ball.position; }
Vec2 ballInRobotFrame(const SkillHarness& h) { return toRobotFrame(me(h).pose, ballTrue(h)); }
}  // namespace

TEST_CASE("ApproachBall ends within reach behind the ball facing the goal", "[skills][ball]") {
  // From behind, from the side and from in front of the ball (it must go around).
  const Pose2 starts[] = {{-1.0, 0.2, 0}, {1.0, 1.5, -1.57}, {2.2, -0.3, 3.14}};
  int seed = 1;
  for (const Pose2& start : starts) {
    SkillHarness h(registerBallSkills, testConfig(1, 1), static_cast<std::uint64_t>(seed++));
    REQUIRE(h.load("<ApproachBall/>"));
    h.clearField();
    h.sim.placeRobot(0, 0, start);
    h.sim.placeBall(Vec2(1.0, 0.0));
    // The robot first has to find the ball with its head: look at it (the ball is known to
    // the world model from the first sighting on).
    h.sim.placeRobot(0, 0, Pose2{start.x, start.y, std::atan2(0.0 - start.y, 1.0 - start.x)});
    h.step();
    REQUIRE(h.world.ballAge < 1.0);
    const Status s = h.runFor(40.0);
    INFO("start " << start.x << "," << start.y);
    REQUIRE(s == Status::Success);
    const Vec2 rel = ballInRobotFrame(h);
    CHECK(rel.x() > 0.19);
    CHECK(rel.x() < 0.35);  // sim2d kicks up to kick.reach = 0.35
    CHECK(std::abs(rel.y()) < 0.13);
    const double toGoal = std::atan2(0.0 - ballTrue(h).y(), 4.5 - ballTrue(h).x());
    CHECK(std::abs(wrapAngle(me(h).pose.theta - toGoal)) < 0.4);
    CHECK(me(h).pose.x < ballTrue(h).x());               // behind the ball
    CHECK((ballTrue(h) - Vec2(1.0, 0.0)).norm() < 0.3);  // not shoved around
    CHECK(h.maxCommandedSpeed <= 0.3 + 1e-9);            // ball.approach_speed
  }
}

TEST_CASE("ApproachBall fails when the ball is unknown", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load("<ApproachBall/>"));
  h.setParam("ball.known_age", 0.0);  // no sighting counts
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(-3.0, 0));  // behind: never seen
  CHECK(h.step() == Status::Failure);
}

TEST_CASE("AlignToKick changes only vy and omega and ends facing the target", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load(R"(<AlignToKick target="4.5;0"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0.77, 0.03, 0.3});  // ball in view, 0.3 rad off
  h.sim.placeBall(Vec2(1.0, 0.0));
  h.sim.step();  // perceive the placed scene
  Status s = Status::Running;
  bool onlyLateral = true;
  while (h.sim.time() < 15 && s == Status::Running) {
    s = h.step();
    if (h.command.body == MotionCommand::Body::Velocity && h.command.velocity.x() != 0)
      onlyLateral = false;
  }
  REQUIRE(s == Status::Success);
  CHECK(onlyLateral);
  const double toTarget = std::atan2(-ballTrue(h).y(), 4.5 - ballTrue(h).x());
  CHECK(std::abs(wrapAngle(me(h).pose.theta - toTarget)) < 0.2);
  CHECK(std::abs(ballInRobotFrame(h).y()) < 0.08);
}

TEST_CASE("AlignToKick uses the relaxed tolerance inside the opponent penalty area",
          "[skills][ball]") {
  // 0.18 rad off: within ball.align_tolerance_box (0.25), outside ball.align_tolerance (0.1).
  auto firstStatus = [](const Vec2& ball) {
    SkillHarness h(registerBallSkills);
    REQUIRE(h.load(R"(<AlignToKick target="4.5;0"/>)"));
    h.setParam("ball.align_lateral_tolerance", 0.2);
    h.sim.placeBall(ball);
    h.world.self = Pose2{ball.x() - 0.25, ball.y(), std::atan2(-ball.y(), 4.5 - ball.x()) + 0.18};
    h.world.ballAge = 0;
    h.world.ballSeen = true;
    h.world.ballField = ball;
    h.world.ballRelative = toRobotFrame(h.world.self, ball);
    return h.tickWorld();
  };
  CHECK(firstStatus(Vec2(3.5, 0.0)) == Status::Success);  // in the box: quick shot
  CHECK(firstStatus(Vec2(1.0, 0.0)) == Status::Running);  // outside: strict
}

TEST_CASE("Kick fails at once when the ball is not in reach", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load("<Kick/>"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(1.0, 0));
  h.sim.step();
  CHECK(h.step() == Status::Failure);
}

TEST_CASE("Kick lock holds for the lock time even when the ball moves away slightly",
          "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load(R"(<Kick strength="0"/>)"));  // a kick that does not move the ball
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(0.24, 0));
  h.sim.step();
  REQUIRE(h.step() == Status::Running);
  const double start = h.sim.time();
  h.sim.placeBall(Vec2(0.7, 0.1));  // moved away, still nearer than the release distance (1 m)
  Status s = Status::Running;
  while (s == Status::Running && h.sim.time() < start + 5) {
    s = h.step();
    if (s == Status::Running) CHECK(h.command.body == MotionCommand::Body::Kick);
  }
  CHECK(s == Status::Success);
  CHECK(h.sim.time() - start == Approx(1.0).margin(0.1));  // ball.kick_lock_time
}

TEST_CASE("Kick lock releases early when the ball is far", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load(R"(<Kick strength="0"/>)"));
  h.setParam("ball.kick_lock_time", 3.0);
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(0.24, 0));
  h.sim.step();
  REQUIRE(h.step() == Status::Running);
  REQUIRE(h.step() == Status::Running);
  h.sim.placeBall(Vec2(1.4, 0.0));  // beyond ball.kick_lock_release
  h.sim.step();
  CHECK(h.step() == Status::Success);
}

TEST_CASE("A real kick releases the lock once the ball has gone", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load("<Kick/>"));
  h.setParam("ball.kick_lock_time", 3.0);
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{0, 0, 0});
  h.sim.placeBall(Vec2(0.24, 0));
  h.sim.step();
  const Status s = h.runFor(4.0);
  CHECK(s == Status::Success);
  CHECK(h.sim.time() < 2.0);  // released by distance, long before 3 s
  CHECK(h.sim.state().stats[0].kicks == 1);
  CHECK(ballTrue(h).x() > 1.0);
}

TEST_CASE("Approach, align and kick score against an empty goal most of the time",
          "[skills][ball]") {
  int goals = 0;
  const int runs = 12;
  for (int seed = 1; seed <= runs; ++seed) {
    SkillHarness h(registerBallSkills, testConfig(1, 1), static_cast<std::uint64_t>(seed));
    REQUIRE(h.load(R"(<Sequence><ApproachBall/><AlignToKick/><Kick/></Sequence>)"));
    h.clearField();
    h.sim.placeRobot(0, 0, Pose2{1.8, 0.6 - 0.1 * seed, 0.2});
    h.sim.placeBall(Vec2(2.5, 0.3));
    const int before = h.sim.state().score[0];
    for (int i = 0; i < 30 * 40 && h.sim.state().score[0] == before; ++i) h.step();
    goals += h.sim.state().score[0] > before;
  }
  CHECK(goals >= runs * 3 / 4);
}

TEST_CASE("Dribble pushes the ball toward the target without kicking", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load(R"(<Dribble target="4.5;0"/>)"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{-0.3, 0, 0});
  h.sim.placeBall(Vec2(0.0, 0));
  for (int i = 0; i < 30 * 20; ++i) CHECK(h.step() == Status::Running);
  CHECK(ballTrue(h).x() > 1.5);
  CHECK(std::abs(ballTrue(h).y()) < 0.6);
  CHECK(h.sim.state().stats[0].kicks == 0);
  CHECK(h.maxCommandedSpeed <= 0.3 + 1e-9);
}

TEST_CASE("ClearBall kicks the ball away from the own goal", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load("<ClearBall/>"));
  h.clearField();
  h.sim.placeRobot(0, 0, Pose2{-4.0, 0.3, 0.5});
  h.sim.placeBall(Vec2(-3.5, 0.8));
  REQUIRE(h.runFor(30.0) == Status::Success);
  CHECK(h.sim.state().stats[0].kicks == 1);
  for (int i = 0; i < 60; ++i) h.sim.step();
  CHECK(ballTrue(h).x() > -2.0);  // forward, away from the goal
}

TEST_CASE("Ball skills fail with a clear error when there is no world model", "[skills][ball]") {
  SkillHarness h(registerBallSkills);
  REQUIRE(h.load("<Kick/>"));
  CHECK(h.tickWithoutWorld() == Status::Failure);
  REQUIRE(h.errors.size() == 1);
  CHECK_THAT(h.errors[0], Catch::Contains("no world model"));
}

TEST_CASE("The ball plugin loads and lists its skills, ports and parameters",
          "[skills][ball][plugin]") {
  libero::skills::test::checkPluginManifests(
      "ball", {{"ApproachBall",
                {"target"},
                {"ball.approach_speed", "walk.max_speed", "walk.max_turn", "ball.reach",
                 "ball.kick_half_width", "ball.kick_distance", "ball.approach_angle_tolerance",
                 "ball.known_age"}},
               {"AlignToKick",
                {"target"},
                {"ball.align_tolerance", "ball.align_tolerance_box", "ball.align_lateral_tolerance",
                 "ball.reach", "ball.known_age"}},
               {"Kick",
                {"target", "strength"},
                {"ball.kick_lock_time", "ball.kick_lock_release", "ball.reach",
                 "ball.kick_half_width", "ball.known_age"}},
               {"Dribble",
                {"target"},
                {"ball.dribble_speed", "ball.approach_speed", "walk.max_speed", "walk.max_turn",
                 "ball.known_age"}},
               {"ClearBall",
                {},
                {"ball.clear_max_angle", "ball.clear_angle_tolerance", "ball.clear_strength",
                 "ball.approach_speed", "walk.max_speed", "walk.max_turn", "ball.reach",
                 "ball.kick_half_width", "ball.kick_distance", "ball.kick_lock_time",
                 "ball.kick_lock_release", "ball.known_age"}}});
}
