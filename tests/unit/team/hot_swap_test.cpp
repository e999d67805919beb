// Role swaps at tick boundaries: the old role's running skill is halted, its motion stopped,
// no tick is lost or doubled, and only role-scope data is reset.
#include "team_support.hpp"

#include <catch2/catch.hpp>

using namespace libero;
using namespace libero::test;

namespace {

struct OneRobot {
  Fixture f;
  TempDir dir;
  CountingPlatform platform;
  std::unique_ptr<TeamRuntime> team;
  std::unique_ptr<Match> match;
  OneRobot() {
    addMoveSkills(f.registry);
    moveLog().events.clear();
    auto def = chaserAndKeeperTeam(dir);
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
    match = std::make_unique<Match>(platform, std::vector<TeamRuntime*>{team.get()});
  }
  TeamRobot& robot() { return team->robots().at(0); }
};

}  // namespace

TEST_CASE("hot swap: a swap mid-skill halts the skill and stops its motion at the tick boundary",
          "[team][swap]") {
  OneRobot t;
  t.f.script("keep", {Status::Running});
  for (int i = 0; i < 5; ++i) t.match->cycle();
  REQUIRE(t.platform.last.body == MotionCommand::Body::WalkTo);
  REQUIRE(moveLog().events == std::vector<std::string>{"start:chase"});
  REQUIRE(t.team->requestRole(1, "keeper"));
  CHECK(t.robot().role == "striker");  // nothing happens before the boundary
  CHECK(moveLog().events.size() == 1);
  t.team->applyPendingRoles();
  CHECK(moveLog().events == std::vector<std::string>{"start:chase", "halt:chase"});
  CHECK(t.robot().agent->command().body == MotionCommand::Body::Velocity);
  CHECK(t.robot().agent->command().velocity.norm() == 0);
  t.match->cycle();
  CHECK(t.robot().role == "keeper");
  CHECK(t.f.journal.str() == "start:keep");
}

TEST_CASE("hot swap: no tick is lost or doubled across a swap", "[team][swap]") {
  OneRobot t;
  for (int i = 0; i < 3; ++i) t.match->cycle();
  const auto before = t.robot().agent->cycle();
  t.team->requestRole(1, "keeper");
  t.match->cycle();  // applies the swap, then ticks the new root exactly once
  CHECK(t.robot().agent->cycle() == before + 1);
  CHECK(t.f.journal.count("start:keep") == 1);
  t.match->cycle();
  CHECK(t.robot().agent->cycle() == before + 2);
}

TEST_CASE("hot swap: world, team and robot entries stay; role and subtree entries reset",
          "[team][swap]") {
  OneRobot t;
  auto& schema = t.team->schema();
  SlotId teamSlot = schema.declare("plan", ValueType::Double, Scope::Team);
  SlotId robotSlot = schema.declare("falls", ValueType::Double, Scope::Robot);
  SlotId roleSlot = schema.declare("target", ValueType::Double, Scope::Role);
  t.match->cycle();
  Blackboard& bb = t.robot().agent->blackboard();
  bb.sync();
  bb.set(teamSlot, 1.0);
  bb.set(robotSlot, 2.0);
  bb.set(roleSlot, 3.0);
  t.team->requestRole(1, "keeper");
  t.match->cycle();
  REQUIRE(bb.get<double>(teamSlot));
  CHECK(*bb.get<double>(teamSlot) == 1.0);
  CHECK(*bb.get<double>(robotSlot) == 2.0);
  CHECK(bb.get<double>(roleSlot) == nullptr);
  CHECK(bb.get<double>(t.robot().agent->blackboard().schema().find("time")) != nullptr);
}

TEST_CASE("hot swap: requesting an unknown role is refused and changes nothing", "[team][swap]") {
  OneRobot t;
  CHECK_FALSE(t.team->requestRole(1, "stiker"));
  CHECK_FALSE(t.team->requestRole(9, "keeper"));
  t.match->cycle();
  CHECK(t.robot().role == "striker");
}

TEST_CASE("team messages: every robot sends one message per cycle and decodes its teammates'",
          "[team][message]") {
  OneRobot t;
  t.match->cycle();
  REQUIRE(t.platform.outbox.size() == 1);
  TeamMessage m;
  REQUIRE(decodeTeamMessage(t.platform.outbox[0].data(), t.platform.outbox[0].size(), m) ==
          TeamMessageError::None);
  CHECK(m.number == 1);
  CHECK(m.role == roleId(t.team->def(), "striker"));
  // A teammate's message arrives: it shows up in the world before the tick.
  TeamMessage other = m;
  other.number = 2;
  other.role = roleId(t.team->def(), "keeper");
  std::vector<std::uint8_t> bytes;
  encodeTeamMessage(other, bytes);
  t.platform.inbox = {bytes, {0xde, 0xad}};
  t.match->cycle();
  auto& w = t.robot().world;
  REQUIRE(w.teammates.size() == 1);
  CHECK(w.teammates[0].role == "keeper");
  CHECK(t.robot().inbox.drops().tooShort == 1);
}
