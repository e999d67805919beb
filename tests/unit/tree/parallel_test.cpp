// Parallel and ParallelAll (docs/trees.md; BT.CPP §2.6, §2.7).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

namespace {
std::string three(const std::string& attrs) {
  return "<Parallel " + attrs + "><Act name=\"A\"/><Act name=\"B\"/><Act name=\"C\"/></Parallel>";
}
}  // namespace

TEST_CASE("Parallel defaults: all must succeed, the first failure fails and halts the others",
          "[tree][parallel]") {
  Fixture f;
  load(f, three(""));
  f.script("A", {Status::Running, Status::Success});
  f.script("B", {Status::Running, Status::Failure});
  f.script("C", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A start:B start:C run:A run:B halt:C");
}

TEST_CASE("Parallel: completed children are not ticked again in one activation",
          "[tree][parallel]") {
  Fixture f;
  load(f, three(""));
  f.script("B", {Status::Running, Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B start:C run:B run:B");
}

TEST_CASE(
    "Parallel decides in the middle of the loop: later children are not ticked and running ones "
    "are halted",
    "[tree][parallel][halt]") {
  Fixture f;
  load(f, three("success_count=\"1\""));
  f.script("A", {Status::Running});
  f.script("B", {Status::Success});
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B halt:A");  // C never ticked
}

TEST_CASE("Parallel: negative thresholds count from the number of children", "[tree][parallel]") {
  Fixture f;
  load(f, three("success_count=\"-2\""));  // 3 - 2 + 1 = 2 successes
  f.script("A", {Status::Success});
  f.script("B", {Status::Running});
  f.script("C", {Status::Success});
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A start:B start:C halt:B");
}

TEST_CASE("Parallel: failure when success has become impossible", "[tree][parallel]") {
  Fixture f;
  load(f, three("success_count=\"2\" failure_count=\"3\""));
  f.script("A", {Status::Failure});
  f.script("B", {Status::Failure});
  f.script("C", {Status::Running});
  CHECK(f.tick() == Status::Failure);  // 3 - 2 failed < 2 needed
  CHECK(f.journal.str() == "start:A start:B");
}

TEST_CASE("Parallel: failure_count failures fail the node", "[tree][parallel]") {
  Fixture f;
  load(f, three("success_count=\"1\" failure_count=\"2\""));
  f.script("A", {Status::Failure});
  f.script("B", {Status::Failure});
  f.script("C", {Status::Running});
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("Parallel: success_count=0 succeeds right after child 0, even if it failed",
          "[tree][parallel]") {
  Fixture f;
  load(f, three("success_count=\"0\""));
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A");
}

TEST_CASE("Parallel: success_count below -(N+1) also means 0", "[tree][parallel]") {
  Fixture f;
  load(f, three("success_count=\"-9\""));
  f.script("A", {Status::Running});
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A halt:A");
}

TEST_CASE("Parallel: failure_count=0 fails right after child 0 unless success was reached",
          "[tree][parallel]") {
  Fixture f;
  load(f, three("failure_count=\"0\""));
  f.script("A", {Status::Success});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A");
}

TEST_CASE("Parallel: skipped children count toward success only with a negative success_count",
          "[tree][parallel][skip]") {
  Fixture f;
  load(f, "<Parallel><Check name=\"A\"/><Check name=\"B\"/></Parallel>");
  f.script("A", {Status::Skipped});
  CHECK(f.tick() == Status::Success);  // 1 success + 1 skipped >= 2
  Fixture g;
  load(g, "<Parallel success_count=\"2\"><Check name=\"A\"/><Check name=\"B\"/></Parallel>");
  g.script("A", {Status::Skipped});
  CHECK(g.tick() == Status::Running);  // skipped is re-ticked, never counts
  CHECK(g.tick() == Status::Running);
}

TEST_CASE("Parallel: every child skipped gives SKIPPED", "[tree][parallel][skip]") {
  Fixture f;
  load(f, "<Parallel success_count=\"2\"><Check name=\"A\"/><Check name=\"B\"/></Parallel>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("Parallel: thresholds are re-read every tick", "[tree][parallel]") {
  Fixture f;
  load(f, "<Parallel success_count=\"{need}\"><Act name=\"A\"/><Act name=\"B\"/></Parallel>");
  const SlotId need = f.schema.find("need");
  REQUIRE(need != kNoSlot);
  f.blackboard->set<std::int64_t>(need, 2);
  f.script("A", {Status::Success});
  f.script("B", {Status::Running});
  CHECK(f.tick() == Status::Running);
  f.blackboard->set<std::int64_t>(need, 1);
  CHECK(f.tick() == Status::Success);
}

TEST_CASE(
    "Parallel: a threshold above the number of children read at run time is an error that fails",
    "[tree][parallel][error]") {
  Fixture f;
  load(f, "<Parallel success_count=\"{need}\"><Act name=\"A\"/></Parallel>");
  f.blackboard->set<std::int64_t>(f.schema.find("need"), 5);
  libero::test::ErrorLog log;
  f.ctx.trace = &log;
  CHECK(f.tick() == Status::Failure);
  CHECK(log.text == "Main/Parallel: Parallel needs 5 children for its thresholds but has 1\n");
  CHECK(f.journal.str().empty());
}

TEST_CASE("Parallel: an unwritten threshold entry fails the node", "[tree][parallel][error]") {
  Fixture f;
  load(f, "<Parallel success_count=\"{need}\"><Act name=\"A\"/></Parallel>");
  libero::test::ErrorLog log;
  f.ctx.trace = &log;
  CHECK(f.tick() == Status::Failure);
  CHECK_THAT(log.text, Catch::Contains("Main/Parallel: input port 'success_count' reads "
                                       "blackboard entry 'need', which was never written"));
}

TEST_CASE("Parallel: a halt clears the completed set and halts running children",
          "[tree][parallel][halt]") {
  Fixture f;
  load(f, "<Parallel><Act name=\"A\"/><Act name=\"B\"/></Parallel>");
  f.script("B", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  f.tick();
  CHECK(f.journal.str() == "start:A start:B halt:B start:A start:B");
}

TEST_CASE("Parallel: literal thresholds are checked at load time", "[tree][parallel][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<Parallel success_count=\"abc\"><Act/></Parallel>")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:2:") &&
                               Catch::Contains("'abc' is not a valid int") &&
                               Catch::Contains("success_count"));
  Fixture g;
  CHECK_FALSE(g.load(libero::test::bt("\n<Parallel failure_count=\"3\"><Act/><Act/></Parallel>")));
  CHECK_THAT(g.diag.str(),
             Catch::Contains("test.xml:2:") && Catch::Contains("needs more children than the 2"));
}

TEST_CASE("ParallelAll ticks every child until all have finished", "[tree][parallel]") {
  Fixture f;
  load(f,
       "<ParallelAll max_failures=\"2\"><Act name=\"A\"/><Act name=\"B\"/><Act "
       "name=\"C\"/></ParallelAll>");
  f.script("A", {Status::Failure});
  f.script("B", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);  // only 1 failure < 2
  CHECK(f.journal.str() == "start:A start:B start:C run:B");
}

TEST_CASE("ParallelAll fails when at least max_failures children failed", "[tree][parallel]") {
  Fixture f;
  load(f, "<ParallelAll><Act name=\"A\"/><Act name=\"B\"/></ParallelAll>");
  f.script("A", {Status::Failure});
  f.script("B", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);  // no early exit
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("ParallelAll: max_failures=0 always fails", "[tree][parallel]") {
  Fixture f;
  load(f, "<ParallelAll max_failures=\"0\"><Act name=\"A\"/></ParallelAll>");
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("ParallelAll: negative max_failures counts from the number of children",
          "[tree][parallel]") {
  Fixture f;
  load(f, "<ParallelAll max_failures=\"-1\"><Act name=\"A\"/><Act name=\"B\"/></ParallelAll>");
  f.script("A", {Status::Failure});
  CHECK(f.tick() == Status::Success);  // 1 failure < 2
}

TEST_CASE(
    "ParallelAll: all skipped gives SKIPPED without a reset; skipped children count as finished",
    "[tree][parallel][skip]") {
  Fixture f;
  load(f, "<ParallelAll><Check name=\"A\"/><Act name=\"B\"/></ParallelAll>");
  f.script("A", {Status::Skipped});
  f.script("B", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
  f.script("B", {Status::Success});
  CHECK(f.tick() == Status::Success);
}
