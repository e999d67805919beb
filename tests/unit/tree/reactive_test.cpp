// ReactiveSequence and ReactiveFallback (docs/trees.md; BT.CPP §2.4, §2.5).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("ReactiveSequence re-checks earlier children on every tick", "[tree][reactive]") {
  Fixture f;
  load(f, "<ReactiveSequence><Check name=\"C\"/><Act name=\"A\"/></ReactiveSequence>");
  f.script("A", {Status::Running, Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:A check:C run:A check:C run:A");
}

TEST_CASE("ReactiveSequence halts a later running child when an earlier child fails",
          "[tree][reactive][halt]") {
  Fixture f;
  load(f, "<ReactiveSequence><Check name=\"C\"/><Act name=\"A\"/></ReactiveSequence>");
  f.script("C", {Status::Success, Status::Failure});
  f.script("A", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:C start:A check:C halt:A");
}

TEST_CASE("ReactiveSequence: an earlier child becoming RUNNING halts the later running child",
          "[tree][reactive][halt]") {
  Fixture f;
  load(f, "<ReactiveSequence><Act name=\"E\"/><Act name=\"L\"/></ReactiveSequence>");
  // E succeeds at once on tick 1 (L starts running); on tick 2 E is restarted (it was reset)
  // and runs, so L is halted.
  f.script("E", {Status::Success, Status::Running});
  f.script("L", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "start:E start:L start:E halt:L");
}

TEST_CASE("ReactiveSequence: earlier stateful children are restarted, not resumed, on every tick",
          "[tree][reactive]") {
  Fixture f;
  load(f, "<ReactiveSequence><Act name=\"E\"/><Act name=\"L\"/></ReactiveSequence>");
  f.script("L", {Status::Running});
  f.tick();
  f.tick();
  CHECK(f.journal.count("start:E") == 2);
  CHECK(f.journal.count("run:E") == 0);
}

TEST_CASE(
    "ReactiveSequence: a skipped earlier child is stepped over and the running child continues",
    "[tree][reactive][skip]") {
  Fixture f;
  load(f, "<ReactiveSequence><Check name=\"C\"/><Act name=\"A\"/></ReactiveSequence>");
  f.script("C", {Status::Success, Status::Skipped});
  f.script("A", {Status::Running, Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "check:C start:A check:C run:A");
}

TEST_CASE("ReactiveSequence: SKIPPED only when every child was skipped in this tick",
          "[tree][reactive][skip]") {
  Fixture f;
  load(f, "<ReactiveSequence><Check name=\"A\"/><Check name=\"B\"/></ReactiveSequence>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Skipped, Status::Success});
  CHECK(f.tick() == Status::Skipped);
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("ReactiveSequence rejects a second AsyncSequence child at load time",
          "[tree][reactive][load]") {
  Fixture f;
  CHECK_FALSE(
      f.load(libero::test::bt("<ReactiveSequence>\n"
                              "<AsyncSequence><Act/></AsyncSequence>\n"
                              "<AsyncSequence><Act/></AsyncSequence>\n"
                              "</ReactiveSequence>")));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:3:1") && Catch::Contains("only one AsyncSequence child"));
}

TEST_CASE("ReactiveSequence accepts explicit-form children (a fixed BT.CPP quirk)",
          "[tree][reactive][load][difference]") {
  Fixture f;
  load(f,
       "<ReactiveSequence><Condition ID=\"Check\" name=\"C\"/><Action ID=\"Act\" "
       "name=\"A\"/></ReactiveSequence>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:A");
}

TEST_CASE("ReactiveFallback halts a later running child when an earlier child succeeds",
          "[tree][reactive][halt]") {
  Fixture f;
  load(f, "<ReactiveFallback><Check name=\"C\"/><Act name=\"A\"/></ReactiveFallback>");
  f.script("C", {Status::Failure, Status::Failure, Status::Success});
  f.script("A", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:A check:C run:A check:C halt:A");
}

TEST_CASE("ReactiveFallback: all children failed gives FAILURE, all skipped gives SKIPPED",
          "[tree][reactive][skip]") {
  Fixture f;
  load(f, "<ReactiveFallback><Check name=\"A\"/><Check name=\"B\"/></ReactiveFallback>");
  f.script("A", {Status::Failure, Status::Skipped});
  f.script("B", {Status::Failure, Status::Skipped});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("ReactiveFallback: a running child halts the other children", "[tree][reactive][halt]") {
  Fixture f;
  load(f, "<ReactiveFallback><Act name=\"E\"/><Act name=\"L\"/></ReactiveFallback>");
  f.script("E", {Status::Failure, Status::Running});
  f.script("L", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "start:E start:L start:E halt:L");
}
