// Reloader: edited files are rebuilt on the worker and swapped in between ticks; a broken edit
// keeps the old program and reports every error with file:line:col; roles sharing a file are
// swapped together or not at all.
#include <libero/match.hpp>
#include <libero/reloader.hpp>

#include "reload_files.hpp"
#include "support/fixtures.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <thread>

using namespace libero;
using namespace libero::test;

namespace {

const char* kTree = R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/></Sequence></BehaviorTree></root>)";

struct Team {
  Fixture f;
  ReloadFiles files;
  std::unique_ptr<TeamRuntime> team;
  Team(int robots) {
    TeamDef def;
    def.name = "T";
    std::string shared = files.write("shared.xml", kTree);
    for (const char* key : {"striker", "supporter"}) {
      RoleDef r;
      r.name = key;
      r.behavior = shared;
      def.roles[key] = r;
    }
    for (int n = 1; n <= robots; ++n)
      def.robots.push_back({n, n % 2 ? "striker" : "supporter", {}});
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
  }
  void tick(double t) {
    for (auto& r : team->robots()) r.agent->tick(t, nullptr);
  }
};

}  // namespace

TEST_CASE("reloader: an edit with a syntax error keeps the old program and reports file:line:col",
          "[reload]") {
  Team t(2);
  Reloader reloader({t.team.get()});
  auto before = t.team->program("striker");
  t.files.write(
      "shared.xml",
      "<root main_tree_to_execute=\"M\">\n  <BehaviorTree ID=\"M\">\n    <Sequence>\n</root>");
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  CHECK(t.team->program("striker") == before);
  CHECK(t.team->program("supporter") == t.team->program("supporter"));
  CHECK(reloader.stats().rejected == 1);
  INFO(log.str());
  CHECK(log.str().find("kept the running program") != std::string::npos);
  CHECK(log.str().find("shared.xml:") != std::string::npos);
  CHECK(reloader.lastErrors().size() >= 1);
  // Not rebuilt again until the next edit.
  std::ostringstream quiet;
  CHECK_FALSE(reloader.check(quiet));
  CHECK(quiet.str().empty());
}

TEST_CASE("reloader: an unknown node is reported with did-you-mean and nothing is swapped",
          "[reload]") {
  Team t(2);
  Reloader reloader({t.team.get()});
  auto striker = t.team->program("striker");
  auto supporter = t.team->program("supporter");
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Atc name="B"/></Sequence></BehaviorTree></root>)");
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  CHECK(t.team->program("striker") == striker);  // both roles use the file: both or none
  CHECK(t.team->program("supporter") == supporter);
  CHECK(log.str().find("shared.xml:2:") != std::string::npos);
  CHECK(log.str().find("Act") != std::string::npos);
}

TEST_CASE(
    "reloader: a valid edit swaps every role using the file, keeping unchanged running skills",
    "[reload]") {
  Team t(2);
  t.f.script("A", {Status::Success});
  t.f.script("B", {Status::Running});
  t.tick(0);
  Reloader reloader({t.team.get()});
  t.f.journal.events.clear();
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="B"/><Act name="C"/></Sequence></BehaviorTree></root>)");
  std::ostringstream log;
  CHECK(reloader.check(log));
  INFO(log.str());
  CHECK(t.team->program("striker")->nodes().size() == 5);
  CHECK(t.team->program("supporter")->nodes().size() == 5);
  for (auto& r : t.team->robots()) CHECK(r.agent->program() == t.team->program(r.role));
  t.tick(0.1);
  CHECK(t.f.journal.str() == "run:B run:B");  // both robots' B kept running, no start
  CHECK(reloader.stats().reloads == 1);
  CHECK(reloader.stats().lastBuildSeconds > 0);
}

TEST_CASE("reloader: poll checks the files at most once per interval", "[reload]") {
  Team t(1);
  Reloader reloader({t.team.get()});
  reloader.interval = 60;
  auto before = t.team->program("striker");
  t.files.write(
      "shared.xml",
      R"(<root main_tree_to_execute="M"><BehaviorTree ID="M"><Act name="A"/></BehaviorTree></root>)");
  std::ostringstream log;
  for (int i = 0; i < 50; ++i) {  // too early: the worker is never asked
    CHECK_FALSE(reloader.poll(log));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  CHECK(t.team->program("striker") == before);
  reloader.interval = 0;
  bool swapped = false;
  for (int i = 0; i < 10000 && !swapped; ++i) {
    swapped = reloader.poll(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  CHECK(swapped);
}

TEST_CASE("reloader: reloadAll rebuilds every role (the control channel's reload)", "[reload]") {
  Team t(1);
  Reloader reloader({t.team.get()});
  auto before = t.team->program("striker");
  std::string message;
  std::ostringstream log;
  CHECK(reloader.reloadAll(message, log));
  CHECK(message.rfind("reloaded striker, supporter", 0) == 0);
  CHECK(log.str().rfind("libero: reload: reloaded striker, supporter", 0) == 0);
  CHECK(t.team->program("striker") != before);
}

TEST_CASE("reloader: a rejected reloadAll names each problem once, in its reply and its log",
          "[reload]") {
  Team t(2);
  Reloader reloader({t.team.get()});
  auto before = t.team->program("striker");
  // Both roles read the file: its mistake is found by both builds.
  const std::string path =
      t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Kik/></Sequence></BehaviorTree></root>)");
  std::string message;
  std::ostringstream log;
  CHECK_FALSE(reloader.reloadAll(message, log));
  INFO(message);
  INFO(log.str());
  const std::string problem = path + ":2:28: error: unknown node 'Kik'";
  CHECK(message.rfind("1 error(s); kept the running program of striker, supporter: " + problem,
                      0) == 0);
  CHECK(message.find('\n') == std::string::npos);  // one reply line
  const std::string text = log.str();
  CHECK(text.find(problem) != std::string::npos);
  CHECK(text.find(problem) == text.rfind(problem));
  CHECK(t.team->program("striker") == before);
}

TEST_CASE(
    "reloader: poll never waits for the build; the program goes live at a later tick boundary",
    "[reload]") {
  Team t(2);
  Reloader reloader({t.team.get()});
  reloader.interval = 0;
  auto before = t.team->program("striker");
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));  // the worker is idle, nothing changed
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Act name="C"/></Sequence></BehaviorTree></root>)");
  // Every poll returns at once; the swap happens in one of them, never half-way.
  bool swapped = false;
  int polls = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!swapped && std::chrono::steady_clock::now() < give_up) {
    CHECK(t.team->program("striker") == before);
    swapped = reloader.poll(log);
    ++polls;
    t.tick(0.1 * polls);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  INFO(log.str());
  REQUIRE(swapped);
  CHECK(polls >= 2);  // the poll that saw the change did not also swap it
  CHECK(t.team->program("striker") != before);
  CHECK(t.team->program("supporter")->nodes().size() == 4);
  for (auto& r : t.team->robots()) CHECK(r.agent->program() == t.team->program(r.role));
  CHECK(reloader.stats().lastLatencySeconds >= reloader.stats().lastSwapSeconds);
}

TEST_CASE("reloader: a new key declared by an edit is appended to the team's schema at the swap",
          "[reload]") {
  Team t(1);
  Reloader reloader({t.team.get()});
  const std::size_t slots = t.team->schema().size();
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><SetBlackboard output_key="{fresh_key}" value="3"/><Act name="A"/></Sequence></BehaviorTree></root>)");
  std::ostringstream log;
  const bool ok = reloader.check(log);
  INFO(log.str());
  REQUIRE(ok);
  CHECK(t.team->schema().size() > slots);
  CHECK(t.team->schema().find("fresh_key") != kNoSlot);
  t.tick(0.1);  // the blackboards grow at the next tick
}

namespace {
// A node whose factory throws, as a broken plugin's might: the rebuild runs on the worker.
class Throws final : public SyncSkill {
 public:
  explicit Throws(const NodeConfig& c) : SyncSkill(c) { throw std::runtime_error("boom"); }

 protected:
  Status evaluate(TickContext&) override { return Status::Success; }
};
}  // namespace

TEST_CASE("reloader: a rebuild that throws is rejected and the worker keeps serving edits",
          "[reload]") {
  Team t(2);
  NodeManifest m{"Throws", NodeCategory::Action, "throws when made", {}, {}, "test", 0, 0};
  REQUIRE(t.f.registry.addSkill<Throws>(m));
  Reloader reloader({t.team.get()});
  auto before = t.team->program("striker");
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/><Throws/></Sequence></BehaviorTree></root>)");
  std::ostringstream log;
  CHECK_FALSE(reloader.check(log));
  CHECK(t.team->program("striker") == before);
  CHECK_THAT(log.str(), Catch::Contains("rebuild failed: boom"));
  t.files.write("shared.xml", R"(<root main_tree_to_execute="M"><BehaviorTree ID="M">
  <Sequence><Act name="A"/></Sequence></BehaviorTree></root>)");
  std::ostringstream ok;
  CHECK(reloader.check(ok));
  CHECK(t.team->program("striker") != before);
}
