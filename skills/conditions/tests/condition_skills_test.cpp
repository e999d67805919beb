// The conditions plugin's skills on crafted world models (docs/skills.md).
#include <catch2/catch.hpp>
#include <libero_skills/geometry.hpp>
#include <plugin_check.hpp>
#include <skill_harness.hpp>

#include "src/condition_skills.hpp"

using namespace libero;
using libero::skills::registerConditionSkills;
using libero::skills::toRobotFrame;
using libero::skills::test::SkillHarness;

namespace {

// A harness running `xml` on a world with the robot at `self` and, when given, its own fresh
// sighting of the ball at `ball`.
struct Case {
  explicit Case(const std::string& xml) : h(registerConditionSkills) {
    const bool loaded = h.load(xml);
    INFO(h.diag.str());
    REQUIRE(loaded);
  }
  Case& self(const Pose2& p) {
    h.world.self = p;
    return *this;
  }
  Case& ball(const Vec2& b, double age = 0) {
    h.world.ballAge = age;
    h.world.ballSeen = age == 0;
    h.world.ballField = b;
    h.world.ballRelative = toRobotFrame(h.world.self, b);
    return *this;
  }
  Status tick() { return h.tickWorld(); }
  SkillHarness h;
};

PerceivedRobot robotAt(int number, const Vec2& p, bool teammate, double timeToBall = 1e9) {
  PerceivedRobot r;
  r.number = number;
  r.pose = Pose2{p.x(), p.y(), 0};
  r.teammate = teammate;
  r.timeToBall = timeToBall;
  return r;
}

}  // namespace

TEST_CASE("BallSeen follows this cycle's sighting", "[skills][conditions]") {
  Case c("<BallSeen/>");
  CHECK(c.tick() == Status::Failure);
  c.ball({1, 0});
  CHECK(c.tick() == Status::Success);
  c.ball({1, 0}, 0.5);
  CHECK(c.tick() == Status::Failure);
}

TEST_CASE("BallKnown: an own sighting younger than ball.known_age, or a team ball",
          "[skills][conditions]") {
  Case c("<BallKnown/>");
  CHECK(c.tick() == Status::Failure);  // never seen (age 1e9)
  c.ball({1, 0}, 2.9);
  CHECK(c.tick() == Status::Success);
  c.ball({1, 0}, 3.1);
  CHECK(c.tick() == Status::Failure);
  c.h.world.teamBalls.push_back(TeamBallObservation{2, Vec2(0.5, 0.5), 1.0, 0.4});
  CHECK(c.tick() == Status::Success);
  c.h.setParam("ball.known_age", 0.2);
  CHECK(c.tick() == Status::Failure);  // the team ball is too old as well now
}

TEST_CASE("BallNear compares the ball distance with its input", "[skills][conditions]") {
  Case c(R"(<BallNear distance="0.5"/>)");
  c.self({0, 0, 0}).ball({0.4, 0.1});
  CHECK(c.tick() == Status::Success);
  c.ball({0.6, 0});
  CHECK(c.tick() == Status::Failure);
  Case d("<BallNear/>");  // default 0.5
  d.self({1, 1, 2}).ball({1.3, 1.3});
  CHECK(d.tick() == Status::Success);
}

TEST_CASE("HasBall: the own ball within ball.reach in front", "[skills][conditions]") {
  Case c("<HasBall/>");
  c.self({0, 0, 0}).ball({0.25, 0.02});
  CHECK(c.tick() == Status::Success);
  c.ball({-0.25, 0});  // behind
  CHECK(c.tick() == Status::Failure);
  c.ball({0.2, 0.2});  // beside
  CHECK(c.tick() == Status::Failure);
  c.ball({0.5, 0});  // too far
  CHECK(c.tick() == Status::Failure);
  c.self({1, 0, 1.57}).ball({1.0, 0.25});  // in front of a robot facing +y
  CHECK(c.tick() == Status::Success);
}

TEST_CASE("InShootingRange: ball closer to the opponent goal than striker.shoot_distance",
          "[skills][conditions]") {
  Case c("<InShootingRange/>");
  c.ball({2.5, 0.5});  // 2.06 m from (4.5, 0)
  CHECK(c.tick() == Status::Success);
  c.ball({1.0, 0});
  CHECK(c.tick() == Status::Failure);
  c.h.setParam("striker.shoot_distance", 4.0);  // a tuner lowering the threshold (Finishing)
  CHECK(c.tick() == Status::Success);
  c.ball({1.0, 0}, 10);  // unknown ball
  CHECK(c.tick() == Status::Failure);
}

TEST_CASE("Fallen and Penalized read the robot's state", "[skills][conditions]") {
  Case f("<Fallen/>");
  CHECK(f.tick() == Status::Failure);
  f.h.world.fallen = true;
  CHECK(f.tick() == Status::Success);
  Case p("<Penalized/>");
  CHECK(p.tick() == Status::Failure);
  p.h.world.penalized = true;
  CHECK(p.tick() == Status::Success);
}

TEST_CASE("GameStateIs compares the game state by name", "[skills][conditions]") {
  Case c(R"(<GameStateIs state="playing"/>)");
  c.h.world.gameState = GameState::Ready;
  CHECK(c.tick() == Status::Failure);
  c.h.world.gameState = GameState::Playing;
  CHECK(c.tick() == Status::Success);
  Case r(R"(<GameStateIs state="ready"/>)");
  r.h.world.gameState = GameState::Ready;
  CHECK(r.tick() == Status::Success);
}

TEST_CASE("GameStateIs: an unknown state name is a load error, or from an entry a run-time one",
          "[skills][conditions]") {
  SkillHarness literal(registerConditionSkills);
  CHECK_FALSE(literal.load(R"(<GameStateIs state="plying"/>)"));
  CHECK_THAT(literal.diag.str(), Catch::Contains("'plying' is not a value of port 'state'") &&
                                     Catch::Contains("did you mean 'playing'?"));
  Case c(R"(<Sequence><SetBlackboard output_key="{wanted}" value="plying"/>)"
         R"(<GameStateIs state="{wanted}"/></Sequence>)");
  CHECK(c.tick() == Status::Failure);
  REQUIRE(c.h.errors.size() == 1);
  CHECK_THAT(c.h.errors[0],
             Catch::Contains("unknown game state 'plying'") && Catch::Contains("'playing'"));
}

TEST_CASE("LeadsAttack: true without teammates, by smallest time to ball otherwise",
          "[skills][conditions]") {
  Case c("<LeadsAttack/>");
  c.self({0, 0, 0}).ball({1.0, 0});    // 1 m straight ahead: 1 / 0.35 = 2.86 s
  CHECK(c.tick() == Status::Success);  // no teammate known
  c.h.world.teammates.push_back(robotAt(3, {0.8, 0}, true, 0.5));
  Case d("<LeadsAttack/>");
  d.self({0, 0, 0}).ball({1.0, 0});
  d.h.world.teammates.push_back(robotAt(3, {0.8, 0}, true, 0.5));
  CHECK(d.tick() == Status::Failure);  // the teammate is much faster
  d.h.world.teammates[0].timeToBall = 5.0;
  CHECK(d.tick() == Status::Success);
  d.h.world.teammates[0].fallen = true;  // a fallen teammate does not count
  d.h.world.teammates[0].timeToBall = 0.1;
  CHECK(d.tick() == Status::Success);
}

TEST_CASE("LeadsAttack keeps or yields the lead only beyond the hysteresis margin",
          "[skills][conditions]") {
  Case c("<LeadsAttack/>");
  c.self({0, 0, 0}).ball({1.0, 0});  // mine: 2.857 s
  c.h.world.teammates.push_back(robotAt(2, {0, 1}, true, 3.0));
  CHECK(c.tick() == Status::Success);       // first decision: smaller time leads
  c.h.world.teammates[0].timeToBall = 2.6;  // faster by 0.26 s < margin 0.5
  CHECK(c.tick() == Status::Success);       // I keep the lead
  c.h.world.teammates[0].timeToBall = 2.2;  // faster by 0.66 s
  CHECK(c.tick() == Status::Failure);       // it takes over
  c.h.world.teammates[0].timeToBall = 2.7;  // now I am faster by only 0.16 s
  CHECK(c.tick() == Status::Failure);       // not enough to take it back
  c.h.world.teammates[0].timeToBall = 3.5;
  CHECK(c.tick() == Status::Success);
}

TEST_CASE("LeadsAttack writes its time to the ball", "[skills][conditions]") {
  Case c(R"(<LeadsAttack time_to_ball="{ttb}"/>)");
  c.self({0, 0, 0}).ball({0.0, 0.7});  // 0.7 m at 90 degrees: 2 s + 1.05 s
  c.tick();
  const SlotId slot = c.h.schema.find("ttb");
  REQUIRE(slot != kNoSlot);
  const double* v = c.h.blackboard->get<double>(slot);
  REQUIRE(v != nullptr);
  CHECK(*v == Approx(0.7 / 0.35 + (3.14159265 / 2) / 1.5).epsilon(0.01));
}

TEST_CASE("BallInOwnHalf: the known ball has x < 0", "[skills][conditions]") {
  Case c("<BallInOwnHalf/>");
  c.ball({-1.0, 2.0});
  CHECK(c.tick() == Status::Success);
  c.ball({0.5, 0});
  CHECK(c.tick() == Status::Failure);
}

TEST_CASE("OpponentHasBall: an opponent nearer than all of us and within 0.5 m",
          "[skills][conditions]") {
  Case c("<OpponentHasBall/>");
  c.self({0, 0, 0}).ball({2.0, 0});
  CHECK(c.tick() == Status::Failure);  // nobody there
  c.h.world.opponents.push_back(robotAt(4, {2.3, 0}, false));
  CHECK(c.tick() == Status::Success);
  c.h.world.teammates.push_back(robotAt(2, {2.1, 0.1}, true));  // a teammate is even closer
  CHECK(c.tick() == Status::Failure);
  c.h.world.teammates.clear();
  c.h.world.opponents[0].pose.x = 2.7;  // 0.7 m: not in control
  CHECK(c.tick() == Status::Failure);
}

TEST_CASE("Conditions fail with a clear error when there is no world model",
          "[skills][conditions]") {
  for (const char* xml :
       {"<BallSeen/>", "<Fallen/>", "<LeadsAttack/>", R"(<GameStateIs state="ready"/>)"}) {
    Case c(xml);
    INFO(xml);
    CHECK(c.h.tickWithoutWorld() == Status::Failure);
    REQUIRE(c.h.errors.size() == 1);
    CHECK_THAT(c.h.errors[0], Catch::Contains("no world model"));
  }
}

TEST_CASE("The conditions plugin loads and lists its skills, ports and parameters",
          "[skills][conditions][plugin]") {
  libero::skills::test::checkPluginManifests(
      "conditions",
      {{"BallSeen", {}, {}},
       {"BallKnown", {}, {"ball.known_age"}},
       {"BallNear", {"distance"}, {"ball.known_age"}},
       {"HasBall", {}, {"ball.reach", "ball.kick_half_width", "ball.known_age"}},
       {"InShootingRange", {}, {"striker.shoot_distance", "ball.known_age"}},
       {"Fallen", {}, {}},
       {"Penalized", {}, {}},
       {"GameStateIs", {"state"}, {}},
       {"LeadsAttack",
        {"time_to_ball"},
        {"team.lead_margin", "walk.max_speed", "walk.max_turn", "ball.known_age"}},
       {"BallInOwnHalf", {}, {"ball.known_age"}},
       {"OpponentHasBall", {}, {"ball.opponent_control_distance", "ball.known_age"}}});
}
