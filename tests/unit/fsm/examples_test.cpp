// The shipped state machines (trees/nao2012_*.xml) build and run against stand-in skills with
// the names and ports they assume; the real skills come from the skill plugins.
#include <catch2/catch.hpp>

#include "unit/fsm/fsm_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace libero;
using namespace libero::test;

namespace {

struct World {
  bool penalized = false, fallen = false, ballSeen = false, awayFromGoal = true;
  double ballDistance = 5;
  std::vector<std::string> log;  // "start:WalkToBall(0.8)", "halt:WalkToBall(1)"
};
World* gWorld = nullptr;

class StandInCondition final : public SyncSkill {
 public:
  explicit StandInCondition(NodeConfig& c) : SyncSkill(c) {
    if (c.binding("distance")) distance_ = c.input<double>("distance");
    if (c.binding("tolerance")) tolerance_ = c.input<double>("tolerance");
  }

 private:
  Status evaluate(TickContext& ctx) override {
    const World& w = *gWorld;
    const std::string& id = info().id;
    bool r = id == "IsPenalized"            ? w.penalized
             : id == "HasFallen"            ? w.fallen
             : id == "BallSeen"             ? w.ballSeen
             : id == "BallLost"             ? !w.ballSeen
             : id == "BallCloserThan"       ? w.ballSeen && w.ballDistance < distance_.get(ctx)
             : id == "AwayFromGoalPosition" ? w.awayFromGoal && tolerance_.get(ctx) > 0
                                            : false;
    return r ? Status::Success : Status::Failure;
  }
  Input<double> distance_, tolerance_;
};

// Runs until its goal holds: WalkToBall at the ball, GoToGoalPosition in position, Kick and
// GetUp after two ticks; Stand, LookAround and TrackBall never finish.
class StandInAction final : public Skill {
 public:
  explicit StandInAction(NodeConfig& c) : Skill(c) {
    if (c.binding("speed")) speed_ = c.input<double>("speed");
  }

 private:
  std::string label(TickContext& ctx) const {
    return info().id + (info().id == "WalkToBall" ? "(" + formatValue(speed_.get(ctx)) + ")" : "");
  }
  Status onStart(TickContext& ctx) override {
    gWorld->log.push_back("start:" + label(ctx));
    ticks_ = 0;
    return onRunning(ctx);
  }
  Status onRunning(TickContext&) override {
    const std::string& id = info().id;
    ++ticks_;
    if (id == "WalkToBall") return gWorld->ballDistance < 0.1 ? Status::Success : Status::Running;
    if (id == "GoToGoalPosition") return gWorld->awayFromGoal ? Status::Running : Status::Success;
    if (id == "Kick" || id == "GetUp") return ticks_ >= 2 ? Status::Success : Status::Running;
    return Status::Running;
  }
  void onHalted(TickContext& ctx) override { gWorld->log.push_back("halt:" + label(ctx)); }
  Input<double> speed_;
  int ticks_ = 0;
};

void addStandIns(Registry& r) {
  for (const char* id : {"IsPenalized", "HasFallen", "BallSeen", "BallLost"})
    r.addSkill<StandInCondition>({id, NodeCategory::Condition, "stand-in", {}, {}, "test", 0, 0});
  r.addSkill<StandInCondition>({"BallCloserThan",
                                NodeCategory::Condition,
                                "stand-in",
                                {inputPort("distance", ValueType::Double, "m")},
                                {},
                                "test",
                                0,
                                0});
  r.addSkill<StandInCondition>(
      {"AwayFromGoalPosition",
       NodeCategory::Condition,
       "stand-in",
       {inputPort("tolerance", ValueType::Double, "m", std::string("0.3"))},
       {},
       "test",
       0,
       0});
  for (const char* id : {"Stand", "LookAround", "Kick", "GetUp", "GoToGoalPosition", "TrackBall"})
    r.addSkill<StandInAction>({id, NodeCategory::Action, "stand-in", {}, {}, "test", 0, 0});
  r.addSkill<StandInAction>({"WalkToBall",
                             NodeCategory::Action,
                             "stand-in",
                             {inputPort("speed", ValueType::Double, "m/s", std::string("0.5"))},
                             {},
                             "test",
                             0,
                             0});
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
  CHECK(std::find(r.world.log.begin(), r.world.log.end(), "start:WalkToBall(0.8)") !=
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
  CHECK(std::find(r.world.log.begin(), r.world.log.end(), "halt:WalkToBall(1)") !=
        r.world.log.end());
  r.tick(5);
  CHECK(r.f.root().detail() == "penalized");
  r.world.penalized = false;
  r.tick();
  CHECK(r.f.root().detail() == "initial");
  r.world.fallen = true;
  r.tick();
  CHECK(r.f.root().detail() == "fallen");
  r.world.fallen = false;  // GetUp finishes after two ticks
  r.tick(3);
  CHECK(r.f.root().detail() == "initial");
}

TEST_CASE("Example nao2012_goalie: initial, then badPos and goodPos in turn", "[fsm][examples]") {
  Run r("nao2012_goalie.xml");
  r.tick(25);
  CHECK(r.f.root().detail() == "badPos");
  r.world.awayFromGoal = false;
  r.tick(3);
  CHECK(r.f.root().detail() == "goodPos");
  r.world.awayFromGoal = true;
  r.tick(2);
  CHECK(r.f.root().detail() == "badPos");
  r.world.penalized = true;
  r.tick();
  CHECK(r.f.root().detail() == "penalized");
  CHECK(r.states ==
        std::vector<std::string>{"initial", "badPos", "goodPos", "badPos", "penalized"});
}
