// Inverter, ForceSuccess, ForceFailure, KeepRunningUntilFailure and the decorator rules shared
// by every decorator (docs/trees.md; BT.CPP §1.2, §3).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

namespace {
// The status `decorator` returns over a child returning `child`.
Status over(const std::string& decorator, Status child) {
  Fixture f;
  load(f, "<" + decorator + "><Check name=\"C\"/></" + decorator + ">");
  f.script("C", {child});
  return f.tick();
}
}  // namespace

TEST_CASE("Inverter swaps SUCCESS and FAILURE and passes SKIPPED", "[tree][decorator]") {
  CHECK(over("Inverter", Status::Success) == Status::Failure);
  CHECK(over("Inverter", Status::Failure) == Status::Success);
  CHECK(over("Inverter", Status::Skipped) == Status::Skipped);
}

TEST_CASE("ForceSuccess and ForceFailure map a finished child and pass SKIPPED",
          "[tree][decorator]") {
  CHECK(over("ForceSuccess", Status::Success) == Status::Success);
  CHECK(over("ForceSuccess", Status::Failure) == Status::Success);
  CHECK(over("ForceSuccess", Status::Skipped) == Status::Skipped);
  CHECK(over("ForceFailure", Status::Success) == Status::Failure);
  CHECK(over("ForceFailure", Status::Failure) == Status::Failure);
  CHECK(over("ForceFailure", Status::Skipped) == Status::Skipped);
}

TEST_CASE("Decorators pass RUNNING through and store RUNNING", "[tree][decorator]") {
  for (const char* d : {"Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure"}) {
    Fixture f;
    load(f, std::string("<") + d + "><Act name=\"A\"/></" + d + ">");
    f.script("A", {Status::Running});
    INFO(d);
    CHECK(f.tick() == Status::Running);
    CHECK(f.root().children()[0]->status() == Status::Running);
  }
}

TEST_CASE("Decorator rule: a finished child is reset to IDLE after the decorator's tick",
          "[tree][decorator]") {
  Fixture f;
  load(f, "<Sequence><Inverter><Act name=\"A\"/></Inverter><Act name=\"B\"/></Sequence>");
  f.script("A", {Status::Failure});
  f.script("B", {Status::Running});
  CHECK(f.tick() == Status::Running);
  const Behavior& inverter = *f.root().children()[0]->children()[0];
  CHECK(inverter.status() == Status::Success);  // a control's finished child keeps its status
  CHECK(inverter.children()[0]->status() == Status::Idle);  // a decorator's is reset
}

TEST_CASE("A decorator's halt halts its running child", "[tree][decorator][halt]") {
  Fixture f;
  load(f, "<Inverter><Act name=\"A\"/></Inverter>");
  f.script("A", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:A halt:A");
}

TEST_CASE("KeepRunningUntilFailure restarts a succeeding child on the next tick without a yield",
          "[tree][decorator][keep]") {
  Fixture f;
  load(f, "<KeepRunningUntilFailure><Act name=\"A\"/></KeepRunningUntilFailure>");
  f.script("A", {Status::Success, Status::Success, Status::Failure});
  CHECK(f.tick() == Status::Running);
  CHECK_FALSE(f.ctx.wakeUpRequested);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A start:A start:A");
}

TEST_CASE("KeepRunningUntilFailure over a skipped child keeps RUNNING",
          "[tree][decorator][keep][skip]") {
  CHECK(over("KeepRunningUntilFailure", Status::Skipped) == Status::Running);
}

TEST_CASE("Decorators take exactly one child: 0 or 2 children are load errors",
          "[tree][decorator][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt(
      "<Sequence>\n  <Inverter/>\n  <Inverter><Act/><Act/></Inverter>\n</Sequence>")));
  CHECK_THAT(
      f.diag.str(),
      Catch::Contains("test.xml:2:3: error: Decorator 'Inverter' takes exactly 1 child, found 0") &&
          Catch::Contains(
              "test.xml:3:3: error: Decorator 'Inverter' takes exactly 1 child, found 2"));
}

TEST_CASE("Controls need at least one child", "[tree][control][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<Fallback/>")));
  CHECK_THAT(
      f.diag.str(),
      Catch::Contains("test.xml:2:1: error: Control 'Fallback' takes at least 1 child, found 0"));
}

TEST_CASE("Leaves take no children", "[tree][leaf][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<AlwaysSuccess><Act/></AlwaysSuccess>")));
  CHECK_THAT(
      f.diag.str(),
      Catch::Contains("test.xml:2:1: error: Action 'AlwaysSuccess' takes no children, found 1"));
}
