// Role assignment on sim2d: the rules' guarantees with messages flowing and with messages cut.
#include "team_support.hpp"

#include <catch2/catch.hpp>

using namespace libero;
using namespace libero::test;

namespace {

const std::map<std::string, std::string> kRoles = {
    {"striker",
     R"(<root main_tree_to_execute="S"><BehaviorTree ID="S"><GoToBall name="chase"/></BehaviorTree></root>)"},
    {"defender",
     R"(<root main_tree_to_execute="D"><BehaviorTree ID="D"><GoHome name="guard"/></BehaviorTree></root>)"},
    {"supporter",
     R"(<root main_tree_to_execute="P"><BehaviorTree ID="P"><GoHome name="support"/></BehaviorTree></root>)"},
    {"goalkeeper",
     R"(<root main_tree_to_execute="G"><BehaviorTree ID="G"><GoHome name="keep"/></BehaviorTree></root>)"},
};

struct Game {
  Fixture f;
  TempDir dir;
  std::unique_ptr<SimPlatform> platform;
  std::unique_ptr<TeamRuntime> team;
  std::unique_ptr<Match> match;

  Game(const std::string& rule, double loss, std::vector<std::string> roles,
       std::map<std::string, std::string> options = {}) {
    addMoveSkills(f.registry);
    sim2d::SimConfig config;
    config.robots = {static_cast<int>(roles.size()), 1};
    config.teamChannel.loss = loss;
    config.teamChannel.delay = 0.1;
    platform = std::make_unique<SimPlatform>(config, 5);
    platform->sim.setGameState(sim2d::GameState::Playing);
    team = std::make_unique<TeamRuntime>(0, makeTeam(dir, kRoles, roles, rule, std::move(options)),
                                         f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
    match = std::make_unique<Match>(*platform, std::vector<TeamRuntime*>{team.get()});
  }
  // Robots only perceive the ball in front of them: tests that need every robot to see it
  // place them facing it.
  void place(const std::vector<Pose2>& poses) {
    for (std::size_t i = 0; i < poses.size(); ++i)
      platform->sim.placeRobot(0, static_cast<int>(i), poses[i]);
  }
  int count(const std::string& role) {
    int n = 0;
    for (auto& r : team->robots()) n += r.role == role;
    return n;
  }
};

}  // namespace

TEST_CASE(
    "dynamic_striker: two strikers never coexist for more than a few ticks while messages flow",
    "[team][assignment][sim2d]") {
  Game g("dynamic_striker", 0.0, {"defender", "supporter", "striker"}, {{"hysteresis", "0.5"}});
  std::mt19937 rng(3);
  int run = 0, longest = 0, swaps = 0, noStriker = 0;
  std::string lastStriker;
  for (int cycle = 0; cycle < 30 * 60; ++cycle) {
    if (cycle % 120 == 60) {  // move the ball every 4 s so that the fastest robot changes
      std::uniform_real_distribution<double> x(-4, 4), y(-2.5, 2.5);
      g.platform->sim.placeBall({x(rng), y(rng)});
    }
    if (g.platform->sim.gameState() != sim2d::GameState::Playing)
      g.platform->sim.setGameState(sim2d::GameState::Playing);
    g.match->cycle();
    const int strikers = g.count("striker");
    run = strikers > 1 ? run + 1 : 0;
    longest = std::max(longest, run);
    noStriker += strikers == 0;
    for (auto& r : g.team->robots())
      if (r.role == "striker" && std::to_string(r.number) != lastStriker) {
        if (!lastStriker.empty()) ++swaps;
        lastStriker = std::to_string(r.number);
      }
  }
  INFO("longest run with two strikers: " << longest << " ticks, swaps: " << swaps);
  CHECK(swaps >= 3);    // the rule really reassigned
  CHECK(longest <= 6);  // 0.1 s delay = 3 ticks, plus the swap at the next tick boundary
  CHECK(noStriker < 30 * 60 / 20);
  for (auto& r : g.team->robots()) CHECK(r.inbox.drops().total() == 0);
}

TEST_CASE("dynamic_striker: a robot playing the keep role never strikes and is never swapped",
          "[team][assignment][sim2d]") {
  Game g("dynamic_striker", 0.0, {"goalkeeper", "defender", "striker"},
         {{"hysteresis", "0.5"}, {"keep", "goalkeeper"}});
  std::mt19937 rng(5);
  int keeperCycles = 0, swaps = 0;
  std::string lastStriker;
  for (int cycle = 0; cycle < 30 * 40; ++cycle) {
    if (cycle % 120 == 60) {  // the ball lands next to the keeper every second time
      std::uniform_real_distribution<double> x(-4, 4), y(-2.5, 2.5);
      const Vec2 ball = (cycle / 120) % 2 ? Vec2(-4.0, 0.2) : Vec2(x(rng), y(rng));
      g.platform->sim.placeBall(ball);
    }
    if (g.platform->sim.gameState() != sim2d::GameState::Playing)
      g.platform->sim.setGameState(sim2d::GameState::Playing);
    g.match->cycle();
    keeperCycles += g.team->robots()[0].role == "goalkeeper";
    CHECK(g.count("goalkeeper") == 1);
    for (auto& r : g.team->robots())
      if (r.role == "striker" && std::to_string(r.number) != lastStriker) {
        if (!lastStriker.empty()) ++swaps;
        lastStriker = std::to_string(r.number);
      }
  }
  CHECK(keeperCycles == 30 * 40);  // robot 1 kept the goal, even with the ball at its feet
  CHECK(swaps >= 1);               // while the field players still swapped the striker role
}

TEST_CASE("dynamic_striker: with messages cut every robot keeps a role and keeps moving",
          "[team][assignment][sim2d]") {
  Game g("dynamic_striker", 1.0, {"defender", "supporter", "striker"});
  std::vector<Pose2> start;
  g.match->cycle();
  for (auto& r : g.team->robots()) start.push_back(r.world.self);
  std::vector<double> travelled(3, 0);
  std::mt19937 rng(4);
  for (int cycle = 0; cycle < 30 * 30; ++cycle) {
    if (cycle % 150 == 75) {
      std::uniform_real_distribution<double> x(-4, 4), y(-2.5, 2.5);
      g.platform->sim.placeBall({x(rng), y(rng)});
    }
    if (g.platform->sim.gameState() != sim2d::GameState::Playing)
      g.platform->sim.setGameState(sim2d::GameState::Playing);
    std::vector<Pose2> before;
    for (auto& r : g.team->robots()) before.push_back(r.world.self);
    g.match->cycle();
    for (std::size_t i = 0; i < 3; ++i) {
      auto& r = g.team->robots()[i];
      CHECK_FALSE(r.role.empty());
      travelled[i] += (r.world.self.position() - before[i].position()).norm();
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("robot " << i + 1 << " travelled " << travelled[i]);
    CHECK(g.team->robots()[i].inbox.accepted() == 0);  // nothing got through
    CHECK(travelled[i] > 1.0);
  }
  CHECK(g.count("striker") >= 1);  // the closest as each perceives it still chases
}

TEST_CASE("fixed: roles never change", "[team][assignment][sim2d]") {
  Game g("fixed", 0.0, {"defender", "striker", "supporter"});
  g.platform->sim.placeBall({-3, 0});  // the defender is closest, but the rule is fixed
  for (int cycle = 0; cycle < 200; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[0].role == "defender");
  CHECK(g.team->robots()[1].role == "striker");
}

TEST_CASE("captain: the goalkeeper sends the fastest robot to chase and the others to areas",
          "[team][assignment][sim2d]") {
  Game g("captain", 0.0, {"goalkeeper", "defender", "defender", "supporter", "supporter"},
         {{"attacker", "supporter"}, {"chaser", "striker"}});
  // Opponent half: the chaser, then two attackers and one defender.
  g.platform->sim.placeBall({2.5, 0.5});
  g.place({{-4, 0, 0}, {0, 1, 0}, {0, -1, 0}, {1.5, 0, 0}, {-1, 0, 0}});
  for (int cycle = 0; cycle < 20; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[0].role == "goalkeeper");
  CHECK(g.count("striker") == 1);
  CHECK(g.team->robots()[3].role == "striker");  // the closest
  CHECK(g.count("supporter") == 2);
  CHECK(g.count("defender") == 1);
  // Own half: the chaser, then two defenders and one attacker.
  g.platform->sim.placeBall({-2.5, 0.5});
  g.place({{-4, 0, 0}, {-1, 1, M_PI}, {-1, -1, M_PI}, {0, 0, M_PI}, {-1.5, 0, M_PI}});
  for (int cycle = 0; cycle < 20; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[4].role == "striker");
  CHECK(g.count("striker") == 1);
  CHECK(g.count("defender") == 2);
  CHECK(g.count("supporter") == 1);
}

TEST_CASE("captain: without the captain's messages every robot keeps its role",
          "[team][assignment][sim2d]") {
  Game g("captain", 1.0, {"goalkeeper", "defender", "supporter"}, {{"attacker", "supporter"}});
  g.platform->sim.placeBall({2.5, 0.5});
  g.place({{-4, 0, 0}, {0, 1, 0}, {1.5, 0, 0}});
  for (int cycle = 0; cycle < 150; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[1].role == "defender");
  CHECK(g.team->robots()[2].role == "supporter");
}

TEST_CASE("zones: a robot chases only while the ball is in its chase area",
          "[team][assignment][sim2d]") {
  Game g(
      "zones", 0.0, {"defender", "supporter"},
      {{"zone.1.chase", "-4.5 -3 0 3"}, {"zone.2.chase", "0 -3 4.5 3"}, {"zone.1.home", "-3 0"}});
  g.platform->sim.placeBall({-2, 1});
  g.place({{-1, 0, M_PI}, {1, 0, M_PI}});
  for (int cycle = 0; cycle < 10; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[0].role == "striker");
  CHECK(g.team->robots()[1].role == "supporter");
  g.platform->sim.placeBall({2, 1});
  g.place({{-1, 0, 0}, {1, 0, 0}});
  for (int cycle = 0; cycle < 30; ++cycle) g.match->cycle();
  CHECK(g.team->robots()[0].role == "defender");
  CHECK(g.team->robots()[1].role == "striker");
}

TEST_CASE("assignment: unknown rules, options and missing roles are errors at the team file",
          "[team][assignment]") {
  Fixture f;
  addMoveSkills(f.registry);
  TempDir dir;
  auto check = [&](const std::string& rule, std::map<std::string, std::string> options,
                   const std::string& expected) {
    TeamDef def = makeTeam(dir, kRoles, {"defender"}, rule, std::move(options));
    def.assignmentWhere = {def.path, 4, 13};
    TeamRuntime t(0, def, f.registry);
    Diagnostics diag;
    CHECK_FALSE(t.build(diag));
    INFO(diag.str());
    CHECK(diag.str().find(expected) != std::string::npos);
    CHECK(diag.str().find("team.yaml:4:13") != std::string::npos);
  };
  check("dynamic_strike", {}, "unknown assignment rule 'dynamic_strike'");
  check("dynamic_striker", {{"hysterisis", "1"}}, "did you mean 'hysteresis'");
  check("dynamic_striker", {{"hysteresis", "soon"}}, "expects a number");
  check("dynamic_striker", {{"keep", "goalie"}}, "needs role 'goalie' (option 'keep')");
  check("captain", {}, "needs role 'attacker'");
  check("zones", {{"zone.1.chase", "0 0 x"}}, "expects 'x0 y0 x1 y1'");
}
