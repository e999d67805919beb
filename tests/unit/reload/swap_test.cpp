// The reloader's swap as a match sees it: the worker prepares an edit of every robot's running
// instance, the loop thread applies it between two ticks; untouched nodes keep their objects,
// the team's tables grow by what the new program declared.
#include <libero/loader.hpp>
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include "reload_files.hpp"
#include "support/fixtures.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <sstream>
#include <thread>

using namespace libero;
using namespace libero::test;

namespace {

std::string tree(const std::string& last) {
  std::string x = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M"><ReactiveSequence>)";
  for (int i = 0; i < 10; ++i)
    x += "<Sequence name=\"s" + std::to_string(i) + "\"><Check name=\"c" + std::to_string(i) +
         "\"/><AlwaysSuccess/></Sequence>";
  return x + last + "</ReactiveSequence></BehaviorTree></root>";
}

struct Team {
  Fixture f;
  ReloadFiles files;
  std::string file = files.write("big.xml", tree(R"(<Act name="E"/>)"));
  std::unique_ptr<TeamRuntime> team;
  explicit Team(int robots) {
    f.script("E", {Status::Running});
    TeamDef def;
    def.name = "T";
    RoleDef r;
    r.name = "big";
    r.behavior = file;
    def.roles["big"] = r;
    for (int n = 1; n <= robots; ++n) def.robots.push_back({n, "big", {}});
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
  }
  void tick(double t) {
    for (auto& r : team->robots()) r.agent->tick(t, nullptr);
  }
  std::vector<const Behavior*> objects(TeamRobot& robot) {
    std::vector<const Behavior*> out;
    forEachNode(*robot.agent->root(), [&](const Behavior& b, int) { out.push_back(&b); });
    return out;
  }
};

}  // namespace

TEST_CASE("reloader: every robot's instance is edited in place; untouched nodes keep their objects",
          "[reload]") {
  Team t(3);
  Reloader reloader({t.team.get()});
  t.tick(0.0);
  std::vector<std::vector<const Behavior*>> before;
  for (auto& r : t.team->robots()) before.push_back(t.objects(r));
  t.files.write("big.xml", tree(R"(<Act name="E" value="2"/>)"));
  std::ostringstream log;
  t.f.journal.events.clear();
  REQUIRE(reloader.check(log));
  CHECK(t.f.journal.count("halt:E") == 3);
  CHECK(reloader.stats().lastKeptNodes == 3 * (before[0].size() - 1));
  for (std::size_t k = 0; k < before.size(); ++k) {
    std::vector<const Behavior*> now = t.objects(t.team->robots()[k]);
    REQUIRE(now.size() == before[k].size());
    now.pop_back();  // E, the edited node
    before[k].pop_back();
    CHECK(now == before[k]);
    CHECK(t.team->robots()[k].agent->retainedPrograms() == 1);
  }
  t.f.journal.events.clear();
  t.tick(0.1);
  CHECK(t.f.journal.count("start:E") == 3);
  CHECK(t.f.journal.count("check:c9") == 3);
  CHECK(log.str().find("libero: reload: reloaded big in ") != std::string::npos);
}

namespace {
// A team of `robots` that has ticked once, and whose file got an edit the worker has built:
// the result waits for a poll.
struct EditedTeam {
  Team t;
  Reloader reloader{{t.team.get()}};
  std::ostringstream log;
  explicit EditedTeam(int robots) : t(robots) {
    reloader.interval = 0;
    t.tick(0.0);
  }
  void awaitResult() {
    t.files.write("big.xml", tree(R"(<Act name="E" value="2"/>)"));
    // The worker sees the change on its own; a poll hands it the job it then asks for.
    for (int waited = 0; !reloader.building() && !reloader.pending() && waited < 10000; ++waited) {
      CHECK_FALSE(reloader.poll(log));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (int waited = 0; !reloader.pending() && waited < 10000; ++waited)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    REQUIRE(reloader.pending());
  }
};
}  // namespace

TEST_CASE(
    "reloader: the first poll after the worker finished swaps the result in for every robot "
    "at that tick boundary",
    "[reload]") {
  EditedTeam e(3);
  auto& [t, reloader, log] = e;
  const std::shared_ptr<const Program> old = t.team->program("big");
  e.awaitResult();
  for (auto& r : t.team->robots()) CHECK(r.agent->program() == old);  // until a poll
  CHECK(t.team->program("big") == old);
  CHECK(reloader.poll(log));  // the swap, for every robot of the role at once
  CHECK_FALSE(reloader.pending());
  const std::shared_ptr<const Program> now = t.team->program("big");
  CHECK(now != old);
  for (auto& r : t.team->robots()) CHECK(r.agent->program() == now);
  CHECK(reloader.stats().reloads == 1);
}

TEST_CASE(
    "reloader: the line saying what a poll swapped in is written by the next poll, not in the "
    "swap's cycle",
    "[reload]") {
  EditedTeam e(2);
  auto& [t, reloader, log] = e;
  e.awaitResult();
  REQUIRE(reloader.poll(log));  // the swap
  CHECK(log.str().empty());
  t.tick(0.1);
  reloader.poll(log);
  CHECK(log.str().find("libero: reload: reloaded big in ") == 0);
  CHECK(log.str().back() == '\n');
  const std::string once = log.str();
  reloader.poll(log);  // written once
  CHECK(log.str().substr(0, once.size()) == once);
  CHECK(log.str().find("reloaded big", once.size()) == std::string::npos);
}

TEST_CASE(
    "team: replacing a role's program hands the previous one back, and every robot of "
    "the role runs the new one",
    "[reload]") {
  Team t(2);
  const std::shared_ptr<const Program> old = t.team->program("big");
  Diagnostics diag;
  const Document doc = readXml(tree(R"(<Act name="E" value="3"/>)"), "next.xml", diag);
  const std::shared_ptr<const Program> next =
      buildProgram(t.f.registry, t.team->schema(), t.team->params(), {doc}, "", diag);
  REQUIRE(next);
  std::shared_ptr<const Program> handed = next;
  t.team->replaceProgram("big", handed);
  CHECK(handed == old);
  CHECK(t.team->program("big") == next);
  for (auto& r : t.team->robots()) CHECK(r.agent->program() == next);
}

TEST_CASE("reloader: a reload that declares new keys grows the team's schema with them",
          "[reload]") {
  Team t(2);
  Reloader reloader({t.team.get()});
  t.tick(0.0);
  const std::size_t slots = t.team->schema().size();
  CHECK(t.team->schema().find("fresh_key") == kNoSlot);
  t.files.write("big.xml",
                tree(R"(<SetBlackboard value="7" output_key="{fresh_key}"/><Act name="E"/>)"));
  std::ostringstream log;
  REQUIRE(reloader.check(log));
  const SlotId id = t.team->schema().find("fresh_key");
  REQUIRE(id != kNoSlot);
  CHECK(t.team->schema().size() > slots);
  t.tick(0.1);
  for (auto& r : t.team->robots()) {
    const auto* v = r.agent->blackboard().get<std::int64_t>(id);
    REQUIRE(v);
    CHECK(*v == 7);
  }
  // A second edit against the grown schema still builds and swaps.
  t.files.write("big.xml",
                tree(R"(<SetBlackboard value="8" output_key="{fresh_key}"/><Act name="E"/>)"));
  REQUIRE(reloader.check(log));
  t.tick(0.2);
  CHECK(*t.team->robots()[0].agent->blackboard().get<std::int64_t>(id) == 8);
}

TEST_CASE("reload: a team's schema takes a build's new and changed slots, and only those",
          "[reload]") {
  BlackboardSchema team;
  const SlotId weak = team.declare("weak", ValueType::Any, Scope::Role);
  const SlotId kept = team.declare("kept", ValueType::Double, Scope::Robot);
  BlackboardSchema grown = team;                       // the worker's copy
  grown.declare("weak", ValueType::Int, Scope::Role);  // a weak entry made strong
  const SlotId added = grown.declare("added", ValueType::Bool, Scope::Team);
  const std::vector<SlotId> changed = team.changedIn(grown);
  CHECK(changed == std::vector<SlotId>{weak});
  team.extend(grown, changed);
  CHECK(team.size() == grown.size());
  CHECK(team.info(weak).type == ValueType::Int);
  CHECK(team.info(kept).type == ValueType::Double);
  CHECK(team.find("added") == added);
  CHECK(team.info(added).scope == Scope::Team);
}

TEST_CASE("reload: a team's parameter table takes a build's new declarations", "[reload]") {
  ParamTable team;
  ParamSpec speed;
  speed.name = "speed";
  speed.type = ValueType::Double;
  speed.defaultValue = 0.5;
  const ParamId first = team.declare(speed);
  ParamTable grown = team;
  ParamSpec range = speed;
  range.name = "range";
  const ParamId added = grown.declare(range);
  team.extend(grown);
  CHECK(team.size() == 2);
  CHECK(team.find("speed") == first);
  CHECK(team.find("range") == added);
  CHECK(team.spec(added).name == "range");
}

TEST_CASE(
    "reloader: each robot takes the edit prepared for its own instance, whoever changed role "
    "between the worker's snapshot and the swap",
    "[reload]") {
  // Three robots play `big`, each with an instance of its own lineage (each swapped out and
  // back once); a fourth plays `rest`.
  Team t(3);
  const std::string rest = t.files.write("rest.xml", tree(R"(<Act name="R"/>)"));
  TeamDef def = t.team->def();
  def.roles["rest"] = def.roles["big"];
  def.roles["rest"].name = "rest";
  def.roles["rest"].behavior = rest;
  def.robots.push_back({4, "rest", {}});
  t.team = std::make_unique<TeamRuntime>(0, def, t.f.registry);
  Diagnostics diag;
  REQUIRE(t.team->build(diag));
  for (int n = 1; n <= 3; ++n) {
    REQUIRE(t.team->requestRole(n, "rest"));
    t.team->applyPendingRoles();
    REQUIRE(t.team->requestRole(n, "big"));
    t.team->applyPendingRoles();
  }
  Reloader reloader({t.team.get()});
  reloader.interval = 0;
  std::ostringstream log;
  t.tick(0.0);
  std::vector<std::vector<const Behavior*>> before;
  for (auto& r : t.team->robots()) before.push_back(t.objects(r));
  t.files.write("big.xml", tree(R"(<Act name="E" value="2"/>)"));
  for (int waited = 0; !reloader.pending() && waited < 10000; ++waited) {
    reloader.poll(log);  // hands the worker its job: the snapshot of robots 1-3 in `big`
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE(reloader.pending());
  // Before the swap, robot 1 leaves the role (robots 2 and 3 are now the first two of `big`)
  // and robot 4 takes it, with a fresh instance of the old program.
  REQUIRE(t.team->requestRole(1, "rest"));
  REQUIRE(t.team->requestRole(4, "big"));
  t.team->applyPendingRoles();
  t.tick(0.1);
  before[3] = t.objects(t.team->robots()[3]);
  REQUIRE(reloader.poll(log));
  for (std::size_t k : {1u, 2u, 3u}) {  // robots 2-4: edited in place, every other node kept
    std::vector<const Behavior*> now = t.objects(t.team->robots()[k]);
    REQUIRE(now.size() == before[k].size());
    now.pop_back();  // E, the edited node
    before[k].pop_back();
    CHECK(now == before[k]);
  }
  CHECK(reloader.stats().lastKeptNodes == 3 * (before[1].size()));
}
