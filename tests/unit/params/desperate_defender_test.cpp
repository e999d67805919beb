// Director–Tuner–Engine end to end on sim2d physics: the shipped defender (roles/defender.yaml)
// with the shipped tactics (roles/tactics.yaml), behind 0:1 with two minutes left, against the
// same situation at 0:0. Desperate, the director sets isDesperate, LineDefense moves
// defender.line_x up to 1.5 m and the defender, which does not lead the attack, walks up to the
// line: its mean x over a window lies measurably further forward than when it is not desperate.
#include <libero/match.hpp>
#include <libero/plugin_loader.hpp>
#include <sim2d/adapter.hpp>
#include <sim2d/sim.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

using namespace libero;

namespace {

constexpr int kDefender = 2;  // player number; robot 1 is a teammate that stands by the ball

// sim2d driving team 0 (the defender and a teammate that only stands and sends its team
// messages); the opponents stand where they were placed.
// `opponentGoals` is added to what the defender perceives (the match score), as the sim2d
// physics of scenarios does with `score:`.
class DefenderOnSim2d final : public Platform {
 public:
  DefenderOnSim2d(sim2d::SimConfig config, int opponentGoals)
      : sim(std::move(config), 11), opponentGoals_(opponentGoals) {}
  std::vector<RobotId> robots() const override { return {{0, 1}, {0, kDefender}}; }
  double period() const override { return sim.dt(); }
  double time() const override { return sim.time(); }
  void sense(const RobotId& r, WorldModel& out) override {
    sim2d::toWorldModel(sim, r.team, r.number, out, &filter_);
    out.scoreOpponent += opponentGoals_;
  }
  void act(const RobotId& r, const MotionCommand& c) override {
    sim.setCommand(r.team, r.number - 1, c);
  }
  void send(const RobotId& r, const std::vector<std::uint8_t>& m) override {
    sim.send(r.team, r.number - 1, m);
  }
  void step() override { sim.step(); }
  bool finished() const override { return sim.gameState() == sim2d::GameState::Finished; }
  sim2d::Sim sim;

 private:
  int opponentGoals_;
  sim2d::BallVelocityFilter filter_;
};

struct RunResult {
  double meanX = 0;  // the defender's true x, mean over the window
  bool everDesperate = false, everCounter = false;
  std::vector<ParamExplanation> last;  // the composition of the last tick
  int falls = 0;
};

const Registry& shippedSkills() {
  static Registry registry;
  static bool loaded = false;
  if (!loaded) {
    registerBuiltinNodes(registry);
    PluginLoader plugins;
    plugins.addFolder(LIBERO_PLUGIN_DIR);
    Diagnostics diag;
    plugins.loadAll(registry, diag);
    INFO(diag.str());
    REQUIRE(diag.empty());
    loaded = true;
  }
  return registry;
}

// The ball in the opponent half (2.5, 1.0) with a teammate standing just behind it (so the
// teammate, not the defender, leads the attack), three opponents in front, the defender at
// x = -1 facing the
// ball (isCounterOpportunity is pinned off below). 120 s left in the half; `opponentGoals` 1
// makes the team behind.
RunResult play(int opponentGoals, double seconds, double windowFrom) {
  Diagnostics diag;
  TeamDef def;
  def.name = "Desperate";
  RoleDef role;
  REQUIRE(loadRole(LIBERO_SOURCE_DIR "/roles/defender.yaml", role, diag));
  def.roles["defender"] = role;
  def.tactics = LIBERO_SOURCE_DIR "/roles/tactics.yaml";
  // The teammate stands (Sleep) and its team messages report its time to the ball, so the
  // defender does not lead the attack (LeadsAttack) and positions off the ball.
  const auto dir = std::filesystem::temp_directory_path() / "libero_desperate_defender";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "stand.xml")
      << R"(<root BTCPP_format="4" main_tree_to_execute="TeammateWaits">
  <BehaviorTree ID="TeammateWaits"><Sleep msec="1000000"/></BehaviorTree></root>
)";
  std::ofstream(dir / "stand.yaml") << "role: Stand\nbehavior: stand.xml\n";
  RoleDef stand;
  REQUIRE(loadRole((dir / "stand.yaml").string(), stand, diag));
  def.roles["stand"] = stand;
  def.robots = {{1, "stand", {}}, {kDefender, "defender", {}}};
  TeamRuntime team(0, def, shippedSkills());
  const bool built = team.build(diag);
  INFO(diag.str());
  REQUIRE(built);

  sim2d::SimConfig config;
  config.robots = {2, 3};
  config.game.halfDuration = 120;
  DefenderOnSim2d platform(config, opponentGoals);
  sim2d::Sim& sim = platform.sim;
  sim.placeRobot(0, 0, {2.5, 1.35, -M_PI / 2});  // beside the ball: it must not hide it
  sim.placeRobot(0, kDefender - 1, {-1.0, 0.0, std::atan2(1.0, 3.5)});
  sim.placeRobot(1, 0, {3.5, -1.0, M_PI});
  sim.placeRobot(1, 1, {3.5, -0.2, M_PI});
  sim.placeRobot(1, 2, {3.5, 0.6, M_PI});
  sim.placeBall({2.5, 1.0});
  sim.setGameState(sim2d::GameState::Playing);
  sim.step();  // every robot has perceived the situation before the first tick

  Match match(platform, {&team});
  TeamRobot& defender = *team.robot(kDefender);
  // The counter-attack flag reads opponents_seen, which at 4.5 m is a draw of the detection
  // probability (and the defender turns away from them): pinned off, so that only the score
  // differs between the runs and isDesperate is what moves the line.
  REQUIRE(defender.composer->forceFlag("isCounterOpportunity", false));
  const SlotId desperate = team.schema().find("isDesperate");
  const SlotId counter = team.schema().find("isCounterOpportunity");
  RunResult out;
  double sum = 0;
  int n = 0;
  bool wasFallen = false;
  const int cycles = static_cast<int>(std::lround(seconds / sim.dt()));
  for (int i = 0; i < cycles; ++i) {
    match.cycle();
    const sim2d::RobotState& r = sim.state().robot(0, kDefender - 1);
    out.falls += r.fallen && !wasFallen;
    wasFallen = r.fallen;
    out.everDesperate |= *defender.agent->blackboard().get<bool>(desperate);
    out.everCounter |= *defender.agent->blackboard().get<bool>(counter);
    if (sim.time() >= windowFrom) {
      sum += r.pose.x;
      ++n;
    }
  }
  out.meanX = n ? sum / n : std::nan("");
  TickContext ctx;
  ctx.blackboard = &defender.agent->blackboard();
  ctx.params = &defender.agent->parameters();
  ctx.world = &defender.world;
  out.last = defender.composer->explain(ctx);
  return out;
}

const ParamExplanation& param(const RunResult& r, const std::string& name) {
  for (const auto& e : r.last)
    if (e.name == name) return e;
  FAIL("no parameter " << name);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE(
    "desperate on sim2d: behind late, the defender's mean x advances and the desperate "
    "tuners win",
    "[params][scenario][sim2d]") {
  // 8 s of play; the mean over the last 5 s (after the defender has turned and started walking).
  const double seconds = 8, windowFrom = 3;
  const RunResult level = play(0, seconds, windowFrom);
  const RunResult behind = play(1, seconds, windowFrom);
  INFO("mean x over [" << windowFrom << ", " << seconds << "] s: level " << level.meanX
                       << ", behind " << behind.meanX);

  // The situation is what the test says it is: only the score differs.
  CHECK_FALSE(level.everDesperate);
  CHECK(behind.everDesperate);
  CHECK_FALSE(level.everCounter);
  CHECK_FALSE(behind.everCounter);
  CHECK(level.falls == 0);
  CHECK(behind.falls == 0);

  // Measured (seed 11, when the shipped line was at -2.5; it is -2.0 now): level -2.12 (back on
  // the line), behind 0.77 (walking up to the line at 1.5 at the Pressing speed): 2.9 m apart. The
  // margin, 1 m, is about a third of that: a LineDefense that moved the line by less, or a defender
  // that ignored it, fails.
  CHECK(behind.meanX > level.meanX + 1.0);

  // The composed parameters of the last desperate tick: the paper's three tuners are the winners.
  CHECK(param(behind, "defender.line_x").winner == "LineDefense");
  CHECK(param(behind, "defender.line_x").final == Value(1.5));
  CHECK(param(behind, "striker.shoot_distance").winner == "Finishing");
  CHECK(param(behind, "striker.shoot_distance").final == Value(4.0));
  CHECK(param(behind, "walk.max_speed").winner == "Pressing");
  CHECK(param(behind, "walk.max_speed").final == Value(0.5));
  // Not desperate, the same parameters keep the tactics file's defaults.
  CHECK(param(level, "defender.line_x").winner == "default");
  CHECK(param(level, "walk.max_speed").winner == "default");
}
