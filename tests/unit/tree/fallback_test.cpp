// Fallback and AsyncFallback (docs/trees.md; BT.CPP §2.3).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("Fallback tries children in order and succeeds at the first success",
          "[tree][fallback]") {
  Fixture f;
  load(f, "<Fallback><Act name=\"A\"/><Act name=\"B\"/><Act name=\"C\"/></Fallback>");
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B");
}

TEST_CASE("Fallback resumes at the running child", "[tree][fallback]") {
  Fixture f;
  load(f, "<Fallback><Act name=\"A\"/><Act name=\"B\"/></Fallback>");
  f.script("A", {Status::Failure});
  f.script("B", {Status::Running, Status::Failure});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A start:B run:B");
}

TEST_CASE("Fallback: all skipped gives SKIPPED, some skipped and the rest failed gives FAILURE",
          "[tree][fallback][skip]") {
  Fixture f;
  load(f, "<Fallback><Check name=\"A\"/><Check name=\"B\"/></Fallback>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
  f.script("B", {Status::Failure});
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("Fallback: a halt halts the running child and resets the index",
          "[tree][fallback][halt]") {
  Fixture f;
  load(f, "<Fallback><Act name=\"A\"/><Act name=\"B\"/></Fallback>");
  f.script("A", {Status::Failure});
  f.script("B", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  f.tick();
  CHECK(f.journal.str() == "start:A start:B halt:B start:A start:B");
}

TEST_CASE("AsyncFallback yields after a child that failed within one tick",
          "[tree][fallback][yield]") {
  Fixture f;
  load(f, "<AsyncFallback><Act name=\"A\"/><Act name=\"B\"/></AsyncFallback>");
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Running);
  CHECK(f.ctx.wakeUpRequested);
  CHECK(f.journal.str() == "start:A");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B");
}
