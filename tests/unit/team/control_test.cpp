// The control channel: commands over a Unix socket in a temp folder, polled between cycles.
#include <libero/control.hpp>

#include "team_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

#include <future>
#include <thread>

using namespace libero;
using namespace libero::test;

namespace {

struct Controlled {
  Fixture f;
  TempDir dir;
  CountingPlatform platform;
  std::unique_ptr<TeamRuntime> team;
  std::unique_ptr<Match> match;
  std::unique_ptr<MatchControl> control;
  ControlServer server;
  Controlled() {
    addMoveSkills(f.registry);
    auto def = chaserAndKeeperTeam(dir);
    team = std::make_unique<TeamRuntime>(0, def, f.registry);
    Diagnostics diag;
    REQUIRE(team->build(diag));
    match = std::make_unique<Match>(platform, std::vector<TeamRuntime*>{team.get()});
    control = std::make_unique<MatchControl>(*match);
    std::string error;
    REQUIRE(server.open((dir.path / "ctl.sock").string(), error));
  }
  // Sends `line` from another thread while this one keeps polling, as a match loop would.
  std::string ask(const std::string& line) {
    auto reply = std::async(std::launch::async, [&] {
      std::string r, error;
      return controlRequest(server.path(), line, r, error) ? r : "transport " + error;
    });
    while (reply.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready)
      server.poll([&](const std::string& l) { return control->execute(l); });
    return reply.get();
  }
};

}  // namespace

TEST_CASE("control: role swaps a robot at the next tick boundary", "[team][control]") {
  Controlled c;
  c.match->cycle();
  CHECK(c.ask("role 0 1 keeper").rfind("ok", 0) == 0);
  CHECK(c.team->robots()[0].role == "striker");
  c.match->cycle();
  CHECK(c.team->robots()[0].role == "keeper");
  CHECK(c.ask("role 0 1 kepper") == "error unknown role 'kepper' (did you mean 'keeper'?)");
  CHECK(c.ask("role 0 7 keeper") == "error team 0 has no robot 7");
  CHECK(c.ask("role 2 1 keeper") == "error no team 2");
}

TEST_CASE("control: param overrides a robot's parameter on every tick", "[team][control]") {
  Controlled c;
  ParamSpec spec;
  spec.name = "walk.max_speed";
  spec.defaultValue = 0.3;
  spec.min = 0;
  spec.max = 1;
  ParamId id = c.team->params().declare(spec);
  CHECK(c.ask("param 0 1 walk.max_speed 0.2") == "ok walk.max_speed = 0.2 for robot 0:1");
  c.match->cycle();
  CHECK(c.team->robots()[0].agent->parameters().get<double>(id) == Approx(0.2));
  CHECK(c.ask("param 0 1 walk.max_sped 0.2") == "error unknown parameter 'walk.max_sped'");
  CHECK(c.ask("param 0 1 walk.max_speed fast")
            .rfind("error parameter 'walk.max_speed' expects a", 0) == 0);
  CHECK(
      c.ask("param 0 1 walk.max_speed 3").rfind("error parameter 'walk.max_speed' must be in", 0) ==
      0);
  // Not a number is in no range, as the other layers check it.
  CHECK(c.ask("param 0 1 walk.max_speed nan")
            .rfind("error parameter 'walk.max_speed' must be in", 0) == 0);
  CHECK(c.team->robots()[0].agent->parameters().get<double>(id) == Approx(0.2));
}

TEST_CASE("control: pause, step and resume gate the match's cycles", "[team][control]") {
  Controlled c;
  CHECK(c.control->runCycle());
  CHECK(c.ask("pause") == "ok paused");
  CHECK_FALSE(c.control->runCycle());
  CHECK(c.ask("step 2") == "ok stepping 2");
  CHECK(c.ask("status").rfind("ok stepping 2 left, time", 0) == 0);
  CHECK(c.control->runCycle());
  CHECK(c.control->runCycle());
  CHECK_FALSE(c.control->runCycle());
  CHECK(c.ask("step 0") == "error step expects a count >= 1, got '0'");
  CHECK(c.ask("resume") == "ok running");
  CHECK(c.control->runCycle());
  CHECK(c.ask("status").rfind("ok running time 0 cycles 4 0:1=striker", 0) == 0);
}

TEST_CASE("control: reload runs the reload action and reports its result", "[team][control]") {
  Controlled c;
  CHECK(c.ask("reload") == "error reload is not available in this run");
  c.control->reload = [](std::string& m) {
    m = "reloaded striker";
    return true;
  };
  CHECK(c.ask("reload") == "ok reloaded striker");
  CHECK(c.ask("dance").rfind("error bad command 'dance'; commands:", 0) == 0);
}

TEST_CASE("control: a second server does not take over a live socket, and a stale one is reused",
          "[team][control]") {
  TempDir dir;
  const std::string path = (dir.path / "m.sock").string();
  std::string error;
  {
    ControlServer first, second;
    REQUIRE(first.open(path, error));
    CHECK_FALSE(second.open(path, error));
    CHECK(error.find("another process listens on " + path) != std::string::npos);
    second.close();  // made nothing: the first's socket stays
    CHECK(std::filesystem::exists(path));
  }
  ControlServer again;  // the first closed: its socket is gone, the path is free
  CHECK(again.open(path, error));
}

TEST_CASE("control: a client that cannot connect gets a clear error", "[team][control]") {
  TempDir dir;
  std::string reply, error;
  CHECK_FALSE(controlRequest((dir.path / "none.sock").string(), "status", reply, error, 200));
  CHECK(error.find("cannot connect to") != std::string::npos);
}
