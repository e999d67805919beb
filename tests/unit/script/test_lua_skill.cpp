// Lua skills: the file's declaration becomes a manifest, instances follow the Skill life cycle
// (start -> tick -> halt), use the motion/input/output/param API, and fail their node on errors
// while the robot (and the Lua state) keeps going.
#include "script/lua_skill.hpp"
#include "unit/script/script_fixture.hpp"

#include <libero/behavior.hpp>

#include <deque>

#include <catch2/catch.hpp>

using namespace libero;

namespace {

std::string data(const std::string& file) {
  return std::string(LIBERO_SOURCE_DIR) + "/tests/unit/script/data/" + file;
}

struct SkillRig {
  test::ScriptWorld w;
  Registry registry;
  Diagnostics diag;
  std::string id, path;  // the texts of info's views, as a program's arena holds them
  std::string_view idView, pathView;
  NodeInfo info;
  std::vector<PortBinding> ports;
  // What the bindings point to, as a program's manifest and arena hold them (deques keep
  // addresses).
  std::deque<PortSpec> portSpecs;
  std::deque<Value> literals;
  std::unique_ptr<Behavior> node;

  explicit SkillRig(const std::string& file) {
    REQUIRE(loadLuaSkill(data(file), registry, diag));
    REQUIRE(diag.empty());
  }
  void bind(const std::string& port, PortDirection dir, ValueType type, const std::string& key) {
    PortBinding& b = ports.emplace_back();
    b.spec = &portSpecs.emplace_back(PortSpec{port, dir, type, {}, {}, {}, false});
    b.bindSlot(w.slot(key, type));
  }
  void literal(const std::string& port, ValueType type, Value v) {
    PortBinding& b = ports.emplace_back();
    b.spec = &portSpecs.emplace_back(PortSpec{port, PortDirection::Input, type, {}, {}, {}, false});
    b.bindLiteral(&literals.emplace_back(std::move(v)));
  }
  Behavior& make(const std::string& id) {
    const NodeKind* kind = registry.find(id);
    REQUIRE(kind);
    for (const ParamSpec& s : kind->manifest.params) w.table.declare(s);
    w.refresh();
    this->id = id;
    path = "Main/" + id;
    idView = this->id;
    pathView = path;
    info.idText = info.nameText = &idView;
    info.segmentText = &pathView;
    NodeConfig config(info, kind->manifest, ports, w.table, {});
    node = kind->factory(config);
    return *node;
  }
};

}  // namespace

TEST_CASE("a Lua skill file declares its manifest", "[script][skill]") {
  SkillRig rig("approach.lua");
  const NodeKind* kind = rig.registry.find("LuaApproach");
  REQUIRE(kind);
  const NodeManifest& m = kind->manifest;
  CHECK(m.category == NodeCategory::Action);
  CHECK(m.description == "Walks to a target pose and kicks when the ball is close");
  REQUIRE(m.ports.size() == 3);
  CHECK(m.ports[0].name == "target");
  CHECK(m.ports[0].type == ValueType::Pose2);
  CHECK(m.ports[0].defaultValue == std::optional<std::string>("1;2;0.5"));
  CHECK(m.ports[1].defaultValue == std::nullopt);  // required
  CHECK(m.ports[2].direction == PortDirection::Output);
  CHECK(m.ports[2].type == ValueType::Int);
  REQUIRE(m.params.size() == 1);
  CHECK(m.params[0].name == "striker.speed");
  CHECK(std::get<double>(m.params[0].defaultValue) == 0.5);
  CHECK(m.params[0].max == 2);
  CHECK(m.params[0].unit == "m/s");
}

TEST_CASE("Lua skill life cycle: start, running, success, halt", "[script][skill]") {
  SkillRig rig("approach.lua");
  rig.literal("target", ValueType::Pose2, Pose2{3, 4, 1});
  rig.bind("ball_distance", PortDirection::Input, ValueType::Double, "ball_distance");
  rig.bind("ticks", PortDirection::Output, ValueType::Int, "ticks");
  Behavior& node = rig.make("LuaApproach");
  rig.w.set<double>("ball_distance", 2.0);

  CHECK(node.tick(rig.w.ctx) == Status::Running);
  CHECK(rig.w.motion.body == MotionCommand::Body::WalkTo);
  CHECK(rig.w.motion.walkTarget == Pose2{3, 4, 1});
  CHECK(rig.w.motion.headPitch == 0.5);  // the parameter's default
  CHECK(*rig.w.get<std::int64_t>("ticks") == 1);

  rig.w.params.set(rig.w.table.find("striker.speed"), 1.25);
  CHECK(node.tick(rig.w.ctx) == Status::Running);
  CHECK(rig.w.motion.headPitch == 1.25);
  CHECK(*rig.w.get<std::int64_t>("ticks") == 2);

  rig.w.set<double>("ball_distance", 0.1);
  CHECK(node.tick(rig.w.ctx) == Status::Success);
  CHECK(rig.w.motion.body == MotionCommand::Body::Kick);
  CHECK(rig.w.motion.kickDirection == 0.25);
  CHECK(rig.w.motion.kickFoot == Foot::Left);
  CHECK(*rig.w.get<std::int64_t>("ticks") == 3);

  // A new run: start resets the count; halt while running calls halt(self).
  node.reset();
  rig.w.set<double>("ball_distance", 2.0);
  CHECK(node.tick(rig.w.ctx) == Status::Running);
  CHECK(*rig.w.get<std::int64_t>("ticks") == 1);
  node.halt(rig.w.ctx);
  CHECK(node.status() == Status::Idle);
  CHECK(rig.w.motion.body == MotionCommand::Body::Special);
  CHECK(rig.w.motion.special == SpecialMotion::Stand);
}

TEST_CASE("each instance has its own self table", "[script][skill]") {
  SkillRig rig("approach.lua");
  rig.literal("target", ValueType::Pose2, Pose2{});
  rig.bind("ball_distance", PortDirection::Input, ValueType::Double, "ball_distance");
  rig.bind("ticks", PortDirection::Output, ValueType::Int, "ticks");
  rig.w.set<double>("ball_distance", 2.0);
  rig.make("LuaApproach");
  std::unique_ptr<Behavior> first = std::move(rig.node);
  Behavior& second = rig.make("LuaApproach");
  first->tick(rig.w.ctx);
  first->tick(rig.w.ctx);
  first->tick(rig.w.ctx);
  CHECK(*rig.w.get<std::int64_t>("ticks") == 3);
  second.tick(rig.w.ctx);
  CHECK(*rig.w.get<std::int64_t>("ticks") == 1);
}

TEST_CASE("a Lua skill that errors fails its node and the next tick works", "[script][skill]") {
  SkillRig rig("failing.lua");
  rig.bind("mode", PortDirection::Input, ValueType::String, "mode");
  Behavior& node = rig.make("LuaFailing");
  for (const char* mode : {"error", "nil", "loop", "memory", "bad", "io"}) {
    INFO(mode);
    rig.w.set<std::string>("mode", mode);
    CHECK(node.tick(rig.w.ctx) == Status::Failure);
    node.reset();
    rig.w.set<std::string>("mode", "ok");
    CHECK(node.tick(rig.w.ctx) == Status::Success);
    node.reset();
  }
  // The unset input is an error too, not a crash.
  SkillRig other("failing.lua");
  other.bind("mode", PortDirection::Input, ValueType::String, "mode");
  CHECK(other.make("LuaFailing").tick(other.w.ctx) == Status::Failure);
}

TEST_CASE("Lua skill load errors are diagnostics with file and line", "[script][skill]") {
  Registry registry;
  auto load = [&](const std::string& file) {
    Diagnostics diag;
    CHECK_FALSE(loadLuaSkill(data(file), registry, diag));
    REQUIRE(diag.size() >= 1);
    return diag.items()[0];
  };
  Diagnostic d = load("syntax_error.lua");
  CHECK(d.where.file == data("syntax_error.lua"));
  CHECK(d.where.line == 6);
  CHECK_THAT(d.message, Catch::StartsWith("syntax error:") && Catch::Contains("expected"));

  d = load("no_tick.lua");
  CHECK(d.where.line == 2);
  CHECK_THAT(d.message, Catch::Contains("no tick function"));

  d = load("bad_type.lua");
  CHECK(d.where.line == 5);
  CHECK_THAT(d.message, Catch::Contains("unknown type 'velocity'"));

  d = load("global_write.lua");
  CHECK(d.where.line == 1);
  CHECK_THAT(d.message, Catch::Contains("cannot assign global 'counter'"));

  d = load("missing.lua");
  CHECK_THAT(d.message, Catch::Contains("cannot read"));

  Diagnostics ok;
  REQUIRE(loadLuaSkill(data("approach.lua"), registry, ok));
  d = load("duplicate.lua");
  CHECK(d.where.line == 3);
  CHECK_THAT(d.message, Catch::Contains("'LuaApproach' is taken"));
}
