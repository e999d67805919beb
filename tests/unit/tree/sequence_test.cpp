// Sequence, AsyncSequence and SequenceWithMemory (docs/trees.md; BT.CPP §2.1, §2.2).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("Sequence resumes at the running child and succeeds when all succeed",
          "[tree][sequence]") {
  Fixture f;
  load(f, "<Sequence><Act name=\"A\"/><Act name=\"B\"/></Sequence>");
  f.script("B", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B run:B");
}

TEST_CASE("Sequence: a failure resets the children and the next activation starts at child 0",
          "[tree][sequence]") {
  Fixture f;
  load(f, "<Sequence><Act name=\"A\"/><Act name=\"B\"/><Act name=\"C\"/></Sequence>");
  f.script("B", {Status::Failure, Status::Success});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A start:B");
  CHECK(f.root().children()[0]->children()[0]->status() == Status::Idle);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B start:A start:B start:C");
}

TEST_CASE("Sequence: a halt halts the running child and restarts from child 0",
          "[tree][sequence][halt]") {
  Fixture f;
  load(f, "<Sequence><Act name=\"A\"/><Act name=\"B\"/></Sequence>");
  f.script("B", {Status::Running});
  CHECK(f.tick() == Status::Running);
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:A start:B halt:B");
  CHECK(f.root().status() == Status::Idle);
  f.tick();
  CHECK(f.journal.str() == "start:A start:B halt:B start:A start:B");
}

TEST_CASE("Sequence: skipped children are stepped over; all skipped gives SKIPPED",
          "[tree][sequence][skip]") {
  Fixture f;
  load(f, "<Sequence><Check name=\"A\"/><Check name=\"B\"/></Sequence>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
  f.script("B", {Status::Success});
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Sequence: a control returning SKIPPED stays RUNNING and is halted by its parent",
          "[tree][sequence][skip]") {
  Fixture f;
  load(f,
       "<Fallback><Sequence name=\"S\"><Check name=\"A\"/></Sequence><Act name=\"B\"/></Fallback>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Running});
  CHECK(f.tick() == Status::Running);
  const Behavior& seq = *f.root().children()[0]->children()[0];
  CHECK(seq.status() == Status::Running);  // BT.CPP §1.4: stored RUNNING, returned SKIPPED
}

TEST_CASE("Sequence: skipped count accumulates over the ticks of one activation",
          "[tree][sequence][skip]") {
  Fixture f;
  load(f, "<Sequence><Check name=\"A\"/><Act name=\"B\"/></Sequence>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Running, Status::Skipped});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Skipped);  // A (tick 1) and B (tick 2) both skipped
}

TEST_CASE("AsyncSequence yields after a child that succeeded within one tick",
          "[tree][sequence][yield]") {
  Fixture f;
  load(f, "<AsyncSequence><Act name=\"A\"/><Act name=\"B\"/><Act name=\"C\"/></AsyncSequence>");
  f.script("B", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.ctx.wakeUpRequested);  // A finished synchronously: yield
  CHECK(f.journal.str() == "start:A");
  CHECK(f.tick() == Status::Running);
  CHECK_FALSE(f.ctx.wakeUpRequested);  // B is running: no yield
  // B was RUNNING before this tick and completes now: no yield, C runs in the same tick.
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B run:B start:C");
}

TEST_CASE("AsyncSequence does not yield after its last child", "[tree][sequence][yield]") {
  Fixture f;
  load(f, "<AsyncSequence><Act name=\"A\"/></AsyncSequence>");
  CHECK(f.tick() == Status::Success);
  CHECK_FALSE(f.ctx.wakeUpRequested);
}

TEST_CASE("Plain Sequence never yields", "[tree][sequence][yield]") {
  Fixture f;
  load(f, "<Sequence><Act name=\"A\"/><Act name=\"B\"/></Sequence>");
  CHECK(f.tick() == Status::Success);
  CHECK_FALSE(f.ctx.wakeUpRequested);
}

TEST_CASE("SequenceWithMemory always yields after a synchronous success",
          "[tree][sequence][memory][yield]") {
  Fixture f;
  load(f, "<SequenceWithMemory><Act name=\"A\"/><Act name=\"B\"/></SequenceWithMemory>");
  CHECK(f.tick() == Status::Running);
  CHECK(f.ctx.wakeUpRequested);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B");
}

TEST_CASE(
    "SequenceWithMemory: a failure keeps the index; the next activation restarts at the failed "
    "child",
    "[tree][sequence][memory]") {
  Fixture f;
  load(f,
       "<SequenceWithMemory><Act name=\"A\"/><Act name=\"B\"/><Act "
       "name=\"C\"/></SequenceWithMemory>");
  f.script("A", {Status::Running, Status::Success});
  f.script("B", {Status::Failure, Status::Success});
  CHECK(f.tick() == Status::Running);  // A running
  CHECK(f.tick() == Status::Failure);  // A succeeds (was running: no yield), B fails
  CHECK(f.journal.str() == "start:A run:A start:B");
  const Behavior& seq = *f.root().children()[0];
  CHECK(seq.children()[0]->status() == Status::Success);  // earlier children keep SUCCESS
  CHECK(f.tick() == Status::Running);  // restarts at B, which succeeds synchronously: yield
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A run:A start:B start:B start:C");
}

TEST_CASE("SequenceWithMemory: the index survives a halt", "[tree][sequence][memory][halt]") {
  Fixture f;
  load(f, "<SequenceWithMemory><Act name=\"A\"/><Act name=\"B\"/></SequenceWithMemory>");
  f.script("B", {Status::Running, Status::Running, Status::Success});
  f.tick();  // A succeeds, yield
  f.tick();  // B running
  f.root().halt(f.ctx);
  CHECK(f.journal.str() == "start:A start:B halt:B");
  CHECK(f.tick() == Status::Running);  // resumes at B (started fresh), A is not re-run
  CHECK(f.journal.str() == "start:A start:B halt:B start:B");
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("SequenceWithMemory: completing every child starts over at child 0",
          "[tree][sequence][memory]") {
  Fixture f;
  load(f, "<SequenceWithMemory><Act name=\"A\"/><Act name=\"B\"/></SequenceWithMemory>");
  f.tick();
  CHECK(f.tick() == Status::Success);
  f.tick();
  CHECK(f.journal.str() == "start:A start:B start:A");
}
