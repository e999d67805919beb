// The shipped state machines (trees/nao2012_*.xml) build and run against stand-in skills with
// the names and ports of the real skills (the plugins are not loaded here; the scenarios in
// tests/tactics/ run the same machines on the real skills).
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace libero;
using namespace libero::test;

namespace {

struct World {
  bool penalized = false, fallen = false, ballSeen = false, atGoal = false;
  double ballDistance = 5;
  std::vector<std::string> log;  // "start:ApproachBall", "halt:ApproachBall"
};
World* gWorld = nullptr;

class StandInCondition final : public SyncSkill {
 public:
  explicit StandInCondition(NodeConfig& c) : SyncSkill(c) {
    if (c.binding("distance")) distance_ = c.input<double>("distance");
  }

 private:
  Status evaluate(TickContext& ctx) override {
    const World& w = *gWorld;
    const std::string_view id = info().id();
    bool r = id == "Penalized"                       ? w.penalized
             : id == "Fallen"                        ? w.fallen
             : id == "BallSeen" || id == "BallKnown" ? w.ballSeen
             : id == "BallNear" ? w.ballSeen && w.ballDistance < distance_.get(ctx)
                                : false;
    return r ? Status::Success : Status::Failure;
  }
  Input<double> distance_;
};

// Runs until its goal holds: ApproachBall at the ball, WalkToPose at the goal, CheckAndStandUp
// when standing, Kick after two ticks; the others never finish.
class StandInAction final : public Skill {
 public:
  explicit StandInAction(NodeConfig& c) : Skill(c) {}

 private:
  Status onStart(TickContext& ctx) override {
    gWorld->log.push_back("start:" + std::string(info().id()));
    ticks_ = 0;
    return onRunning(ctx);
  }
  Status onRunning(TickContext&) override {
    const std::string_view id = info().id();
    ++ticks_;
    if (id == "ApproachBall") return gWorld->ballDistance < 0.1 ? Status::Success : Status::Running;
    if (id == "CheckAndStandUp") return gWorld->fallen ? Status::Running : Status::Success;
    if (id == "Kick") return ticks_ >= 2 ? Status::Success : Status::Running;
    if (id == "WalkToPose") return gWorld->atGoal ? Status::Success : Status::Running;
    return Status::Running;
  }
  void onHalted(TickContext&) override {
    gWorld->log.push_back("halt:" + std::string(info().id()));
  }
  int ticks_ = 0;
};

NodeManifest manifest(const char* id, NodeCategory category, std::vector<PortSpec> ports = {}) {
  return {id, category, "stand-in", std::move(ports), {}, "test", 0, 0};
}

void addStandIns(Registry& r) {
  for (const char* id : {"Penalized", "Fallen", "BallSeen", "BallKnown"})
    r.addSkill<StandInCondition>(manifest(id, NodeCategory::Condition));
  r.addSkill<StandInCondition>(
      manifest("BallNear", NodeCategory::Condition,
               {inputPort("distance", ValueType::Double, "m", std::string("0.5"))}));
  for (const char* id : {"Stand", "Stop", "ScanForBall", "LookAtBall", "CheckAndStandUp"})
    r.addSkill<StandInAction>(manifest(id, NodeCategory::Action));
  r.addSkill<StandInAction>(manifest("WalkToPose", NodeCategory::Action,
                                     {inputPort("target", ValueType::Pose2, "pose")}));
  for (const char* id : {"ApproachBall", "Kick"})
    r.addSkill<StandInAction>(
        manifest(id, NodeCategory::Action,
                 {inputPort("target", ValueType::Vec2, "kick target", std::string("4.5;0"))}));
}

std::string readTree(const std::string& name) {
  auto path = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / ".." / "trees" / name;
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Ticks at 10 Hz and records each state the machine is in after a tick (once per change).
struct Run {
  Fixture f;
  World world;
  std::vector<std::string> states;
  explicit Run(const std::string& file) {
    gWorld = &world;
    addStandIns(f.registry);
    const bool ok = f.load(readTree(file));
    INFO(f.diag.str());
    REQUIRE(ok);
  }
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      f.tick();
      f.ctx.time += 0.1;
      if (states.empty() || states.back() != f.root().detail()) states.push_back(f.root().detail());
    }
  }
};

}  // namespace

TEST_CASE(
    "Example nao2012_field_player: initial, four approach bands, atBall, kick, back to initial",
    "[fsm][examples]") {
  Run r("nao2012_field_player.xml");
  r.tick(10);  // 1 s: still localizing, although the ball is seen
  CHECK(r.f.root().detail() == "initial");
  r.world.ballSeen = true;
  r.tick(12);
  CHECK(r.f.root().detail() == "seeBall_far1");
  for (double d : {2.5, 1.5, 0.8, 0.2, 0.05}) {
    r.world.ballDistance = d;
    r.tick(3);
  }
  r.tick(5);
  CHECK(r.states == std::vector<std::string>{"initial", "seeBall_far1", "seeBall_far2",
                                             "seeBall_far3", "seeBall_far4", "atBall", "kick",
                                             "initial"});
  CHECK(std::find(r.world.log.begin(), r.world.log.end(), "start:ApproachBall") !=
        r.world.log.end());
  CHECK(std::find(r.world.log.begin(), r.world.log.end(), "start:Kick") != r.world.log.end());
}

TEST_CASE("Example nao2012_field_player: penalized and fallen override every state",
          "[fsm][examples]") {
  Run r("nao2012_field_player.xml");
  r.world.ballSeen = true;
  r.tick(25);
  REQUIRE(r.f.root().detail() == "seeBall_far1");
  r.world.penalized = true;
  r.tick();
  CHECK(r.f.root().detail() == "penalized");
  CHECK(r.world.log.back() == "start:Stand");
  CHECK(std::find(r.world.log.begin(), r.world.log.end(), "halt:ApproachBall") !=
        r.world.log.end());
  r.tick(5);
  CHECK(r.f.root().detail() == "penalized");
  r.world.penalized = false;
  r.tick();
  CHECK(r.f.root().detail() == "initial");
  r.world.fallen = true;
  r.tick();
  CHECK(r.f.root().detail() == "fallen");
  r.world.fallen = false;  // CheckAndStandUp succeeds, and the next tick sees action_done
  r.tick(3);
  CHECK(r.f.root().detail() == "initial");
}

TEST_CASE("Example nao2012_goalie: initial, then badPos and goodPos in turn", "[fsm][examples]") {
  Run r("nao2012_goalie.xml");
  // The away-from-position condition is Lua on the world keys self_x, self_y.
  auto place = [&](double x, double y) {
    r.f.blackboard->set(r.f.schema.find("self_x"), x);
    r.f.blackboard->set(r.f.schema.find("self_y"), y);
  };
  place(-3.0, 0.5);
  r.tick(25);
  CHECK(r.f.root().detail() == "badPos");
  r.world.atGoal = true;
  place(-4.2, 0.0);
  r.tick(3);
  CHECK(r.f.root().detail() == "goodPos");
  place(-4.2, 0.25);  // within the tolerance (0.3 m): stays
  r.tick(2);
  CHECK(r.f.root().detail() == "goodPos");
  r.world.atGoal = false;
  place(-4.2, 0.4);
  r.tick(2);
  CHECK(r.f.root().detail() == "badPos");
  r.world.penalized = true;
  r.tick();
  CHECK(r.f.root().detail() == "penalized");
  CHECK(r.states ==
        std::vector<std::string>{"initial", "badPos", "goodPos", "badPos", "penalized"});
}
