// TryCatch (docs/trees.md; BT.CPP §2.11).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("TryCatch runs the try block as a sequence and succeeds", "[tree][trycatch]") {
  Fixture f;
  load(f, "<TryCatch><Act name=\"A\"/><Act name=\"B\"/><Act name=\"Catch\"/></TryCatch>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B");
}

TEST_CASE("TryCatch runs the catch block after a failure, in the same tick, and fails",
          "[tree][trycatch]") {
  Fixture f;
  load(f, "<TryCatch><Act name=\"A\"/><Act name=\"B\"/><Act name=\"Catch\"/></TryCatch>");
  f.script("B", {Status::Failure});
  f.script("Catch", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);  // whatever the catch block returned
  CHECK(f.journal.str() == "start:A start:B start:Catch run:Catch");
}

TEST_CASE("TryCatch: all try children skipped gives SKIPPED", "[tree][trycatch][skip]") {
  Fixture f;
  load(f, "<TryCatch><Check name=\"A\"/><Act name=\"Catch\"/></TryCatch>");
  f.script("A", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("TryCatch: catch_on_halt runs the catch block when halted during the try block",
          "[tree][trycatch][halt]") {
  Fixture f;
  load(f, "<TryCatch catch_on_halt=\"true\"><Act name=\"A\"/><Act name=\"Catch\"/></TryCatch>");
  f.script("A", {Status::Running});
  f.script("Catch", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:A halt:A start:Catch halt:Catch");
}

TEST_CASE("TryCatch: without catch_on_halt a halt only halts the try block",
          "[tree][trycatch][halt]") {
  Fixture f;
  load(f, "<TryCatch><Act name=\"A\"/><Act name=\"Catch\"/></TryCatch>");
  f.script("A", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:A halt:A");
}

TEST_CASE("TryCatch needs at least 2 children", "[tree][trycatch][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<TryCatch><Act/></TryCatch>")));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:2:1") && Catch::Contains("at least 2 children, found 1"));
}
