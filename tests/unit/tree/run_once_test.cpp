// RunOnce (docs/trees.md; BT.CPP §3).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("RunOnce runs the child to its end once, then returns SKIPPED", "[tree][runonce]") {
  Fixture f;
  load(f, "<Sequence><RunOnce><Act name=\"A\"/></RunOnce><Act name=\"B\"/></Sequence>");
  f.script("A", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A run:A start:B start:B");
}

TEST_CASE("RunOnce with then_skip=false returns the remembered result", "[tree][runonce]") {
  Fixture f;
  load(f, "<RunOnce then_skip=\"false\"><Act name=\"A\"/></RunOnce>");
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A");
}

TEST_CASE("RunOnce: the memory survives a halt", "[tree][runonce][halt]") {
  Fixture f;
  load(f, "<RunOnce><Act name=\"A\"/></RunOnce>");
  CHECK(f.tick() == Status::Success);
  f.root().halt(f.ctx);
  CHECK(f.tick() == Status::Skipped);
  CHECK(f.journal.str() == "start:A");
}

TEST_CASE("RunOnce: a child halted while running has not run once", "[tree][runonce][halt]") {
  Fixture f;
  load(f, "<RunOnce><Act name=\"A\"/></RunOnce>");
  f.script("A", {Status::Running, Status::Success});
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A halt:A start:A");
}

TEST_CASE("RunOnce passes a skipped child through and keeps waiting for a real run",
          "[tree][runonce][skip]") {
  Fixture f;
  load(f, "<RunOnce then_skip=\"false\"><Check name=\"A\"/></RunOnce>");
  f.script("A", {Status::Skipped, Status::Failure});
  CHECK(f.tick() == Status::Skipped);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:A check:A");
}
