// Rules shared by every positioning skill, TimeToBall, and loading the plugin.
#include <catch2/catch.hpp>

#include <libero/plugin_loader.hpp>

#include "rig.hpp"

using namespace positioning_test;

TEST_CASE("Every positioning skill fails without a world model", "[positioning]") {
  for (const char* node : {"<GoalkeeperPosition/>", "<DefenderPosition/>", "<UtilityPosition/>",
                           "<SelectPassTarget/>", "<TeamBall/>", "<TimeToBall/>"}) {
    Rig rig(node);
    rig.f.ctx.world = nullptr;
    CHECK(rig.f.tick() == Status::Failure);
  }
}

TEST_CASE("TimeToBall: distance over walk.max_speed plus the turn", "[positioning][timetoball]") {
  Rig rig("<TimeToBall/>");
  rig.world.self = Pose2{0, 0, 0};
  seeBall(rig.world, Vec2(1.5, 0.0));
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<double>("time_to_ball") == Approx(1.5 / 0.35));  // 1.5 m at 0.35 m/s, no turn
  seeBall(rig.world, Vec2(0.0, 1.5));
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<double>("time_to_ball") == Approx(1.5 / 0.35 + M_PI / 2));  // + 90° at 1 rad/s
  rig.setParam("walk.max_speed", 0.5);
  REQUIRE(rig.tick() == Status::Success);
  CHECK(rig.out<double>("time_to_ball") == Approx(3.0 + M_PI / 2));
}

TEST_CASE("The positioning plugin loads with every skill and its manifest",
          "[positioning][plugin]") {
  Registry registry;
  Diagnostics diag;
  PluginLoader loader;
  REQUIRE(loader.load(std::string(LIBERO_PLUGIN_DIR) + "/libero_positioning.so", registry, diag));
  CHECK(diag.empty());
  const LoadedPlugin* p = loader.find("positioning");
  REQUIRE(p);
  CHECK(p->nodes == std::vector<std::string>{"DefenderPosition", "GoalkeeperPosition",
                                             "SelectPassTarget", "TeamBall", "TimeToBall",
                                             "UtilityPosition"});
  const NodeKind* d = registry.find("DefenderPosition");
  REQUIRE(d);
  CHECK(d->manifest.plugin == "positioning");
  CHECK(d->manifest.category == NodeCategory::Action);
  const ParamSpec* line = nullptr;
  for (const auto& s : d->manifest.params)
    if (s.name == "defender.line_x") line = &s;
  REQUIRE(line);
  CHECK(std::get<double>(line->defaultValue) == -2.0);
  CHECK(line->min == -4.5);
  CHECK(line->max == 4.5);
  CHECK(line->unit == "m");
  CHECK(registry.find("SelectPassTarget")->manifest.category == NodeCategory::Condition);
  const PortSpec* receiver = registry.find("SelectPassTarget")->manifest.port("receiver");
  REQUIRE(receiver);
  CHECK(receiver->type == ValueType::Int);
  CHECK(registry.find("TimeToBall")->manifest.port("seconds")->type == ValueType::Double);
  // Every parameter has a description and a unit field, every port a description.
  for (const auto& [id, kind] : registry.kinds()) {
    for (const auto& s : kind.manifest.params) CHECK_FALSE(s.description.empty());
    for (const auto& port : kind.manifest.ports) CHECK_FALSE(port.description.empty());
  }
}
