// Repeat and RetryUntilSuccessful (docs/trees.md; BT.CPP §3).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("Repeat yields between cycles of a synchronous child and succeeds after num_cycles",
          "[tree][repeat][yield]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"3\"><Act name=\"A\"/></Repeat>");
  CHECK(f.tick() == Status::Running);
  CHECK(f.ctx.wakeUpRequested);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK_FALSE(f.ctx.wakeUpRequested);  // no yield after the last cycle
  CHECK(f.journal.str() == "start:A start:A start:A");
}

TEST_CASE("Repeat restarts a child that ran over several ticks in the same tick",
          "[tree][repeat][yield]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"2\"><Act name=\"A\"/></Repeat>");
  f.script("A", {Status::Running, Status::Success, Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);  // A succeeds (was running: no yield) and restarts at once
  CHECK_FALSE(f.ctx.wakeUpRequested);
  CHECK(f.journal.str() == "start:A run:A start:A");
}

TEST_CASE("Repeat fails at the first failure and resets its count", "[tree][repeat]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"3\"><Act name=\"A\"/></Repeat>");
  f.script("A", {Status::Success, Status::Failure, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.tick() == Status::Running);  // count starts over: 3 more cycles
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Repeat: num_cycles 0 or below -1 succeeds without ticking the child", "[tree][repeat]") {
  for (const char* n : {"0", "-2"}) {
    Fixture f;
    load(f, std::string("<Repeat num_cycles=\"") + n + "\"><Act name=\"A\"/></Repeat>");
    CHECK(f.tick() == Status::Success);
    CHECK(f.journal.str().empty());
  }
}

TEST_CASE("Repeat: -1 repeats forever, yielding every cycle", "[tree][repeat][yield]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"-1\"><Act name=\"A\"/></Repeat>");
  for (int i = 0; i < 5; ++i) CHECK(f.tick() == Status::Running);
  CHECK(f.journal.count("start:A") == 5);
}

TEST_CASE("Repeat: a skipped child gives SKIPPED and keeps the count", "[tree][repeat][skip]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"2\"><Check name=\"A\"/></Repeat>");
  f.script("A", {Status::Success, Status::Skipped, Status::Success});
  CHECK(f.tick() == Status::Running);  // 1 of 2
  CHECK(f.tick() == Status::Skipped);
  CHECK(f.tick() == Status::Success);  // 2 of 2: the count was kept
}

TEST_CASE("Repeat: num_cycles is re-read every tick", "[tree][repeat]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"{n}\"><Act name=\"A\"/></Repeat>");
  const SlotId n = f.schema.find("n");
  f.blackboard->set<std::int64_t>(n, 5);
  CHECK(f.tick() == Status::Running);
  f.blackboard->set<std::int64_t>(n, 2);
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Repeat: a halt resets the count", "[tree][repeat][halt]") {
  Fixture f;
  load(f, "<Repeat num_cycles=\"2\"><Act name=\"A\"/></Repeat>");
  f.tick();  // 1 of 2
  f.root().halt(f.ctx);
  CHECK(f.tick() == Status::Running);  // 1 of 2 again
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Repeat: num_cycles is required (a load error, not a run-time error)",
          "[tree][repeat][load][difference]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<Repeat><Act/></Repeat>")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:2:1") &&
                               Catch::Contains("missing the required port 'num_cycles'"));
}

TEST_CASE("Retry yields between attempts of a synchronous child and succeeds at the first success",
          "[tree][retry][yield]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"3\"><Act name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Failure, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.ctx.wakeUpRequested);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:A");
}

TEST_CASE("Retry gives up with FAILURE after num_attempts failures", "[tree][retry]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"2\"><Act name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK_FALSE(f.ctx.wakeUpRequested);
  CHECK(f.tick() == Status::Running);  // a fresh activation
}

TEST_CASE("Retry restarts a child that failed after running in the same tick",
          "[tree][retry][yield]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"2\"><Act name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Running, Status::Failure, Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "start:A run:A start:A");
}

TEST_CASE("Retry: 0 or below -1 fails without ticking; -1 retries forever", "[tree][retry]") {
  for (const char* n : {"0", "-3"}) {
    Fixture f;
    load(f, std::string("<RetryUntilSuccessful num_attempts=\"") + n +
                "\"><Act name=\"A\"/></RetryUntilSuccessful>");
    CHECK(f.tick() == Status::Failure);
    CHECK(f.journal.str().empty());
  }
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"-1\"><Act name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Failure});
  for (int i = 0; i < 5; ++i) CHECK(f.tick() == Status::Running);
}

TEST_CASE("Retry: num_attempts is re-read every tick", "[tree][retry]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"{n}\"><Act name=\"A\"/></RetryUntilSuccessful>");
  const SlotId n = f.schema.find("n");
  f.blackboard->set<std::int64_t>(n, 5);
  f.script("A", {Status::Running, Status::Failure});
  CHECK(f.tick() == Status::Running);
  f.blackboard->set<std::int64_t>(n, 1);
  CHECK(f.tick() == Status::Failure);  // 1 try >= 1: give up instead of restarting
}

TEST_CASE("Retry: a skipped child gives SKIPPED", "[tree][retry][skip]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"2\"><Check name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("Retry: a halt resets the tries", "[tree][retry][halt]") {
  Fixture f;
  load(f, "<RetryUntilSuccessful num_attempts=\"2\"><Act name=\"A\"/></RetryUntilSuccessful>");
  f.script("A", {Status::Failure});
  f.tick();  // 1 of 2
  f.root().halt(f.ctx);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
}
