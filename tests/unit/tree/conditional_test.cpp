// IfThenElse, WhileDoElse and Switch2..Switch6 (docs/trees.md; BT.CPP §2.8 - §2.10).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("IfThenElse runs the then-branch after a successful condition", "[tree][if]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/><Act name=\"E\"/></IfThenElse>");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:T");
}

TEST_CASE("IfThenElse runs the else-branch after a failed condition", "[tree][if]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/><Act name=\"E\"/></IfThenElse>");
  f.script("C", {Status::Failure});
  f.script("E", {Status::Failure});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:C start:E");
}

TEST_CASE("IfThenElse without else fails when the condition fails", "[tree][if]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/></IfThenElse>");
  f.script("C", {Status::Failure});
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:C");
}

TEST_CASE("IfThenElse does not re-check the condition while a branch runs", "[tree][if]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/></IfThenElse>");
  f.script("T", {Status::Running, Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:T run:T run:T");
}

TEST_CASE("IfThenElse waits for a running condition", "[tree][if]") {
  Fixture f;
  load(f, "<IfThenElse><Act name=\"C\"/><Act name=\"T\"/></IfThenElse>");
  f.script("C", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:C run:C start:T");
}

TEST_CASE("IfThenElse passes a skipped branch through", "[tree][if][skip]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Check name=\"T\"/></IfThenElse>");
  f.script("T", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("IfThenElse: a skipped condition is a run-time error that fails the node",
          "[tree][if][skip][error]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/></IfThenElse>");
  f.script("C", {Status::Skipped});
  libero::test::ErrorLog log;
  f.ctx.trace = &log;
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:C");
  CHECK(log.text ==
        "Main/IfThenElse: the condition of IfThenElse was skipped; a condition must succeed or "
        "fail\n");
}

TEST_CASE("IfThenElse: a halt halts the branch and clears the selection", "[tree][if][halt]") {
  Fixture f;
  load(f, "<IfThenElse><Check name=\"C\"/><Act name=\"T\"/></IfThenElse>");
  f.script("T", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  f.tick();
  CHECK(f.journal.str() == "check:C start:T halt:T check:C start:T");
}

TEST_CASE("IfThenElse needs 2 or 3 children at load time", "[tree][if][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<IfThenElse><Check/></IfThenElse>")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:2:1") &&
                               Catch::Contains("'IfThenElse' takes 2 to 3 children, found 1"));
}

TEST_CASE("WhileDoElse re-checks the condition every tick and halts the other branch",
          "[tree][while]") {
  Fixture f;
  load(f, "<WhileDoElse><Check name=\"C\"/><Act name=\"D\"/><Act name=\"E\"/></WhileDoElse>");
  f.script("C", {Status::Success, Status::Failure});
  f.script("D", {Status::Running});
  f.script("E", {Status::Running, Status::Success});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "check:C start:D check:C halt:D start:E check:C run:E");
}

TEST_CASE("WhileDoElse without else fails when the condition fails, halting the running branch",
          "[tree][while]") {
  Fixture f;
  load(f, "<WhileDoElse><Check name=\"C\"/><Act name=\"D\"/></WhileDoElse>");
  f.script("C", {Status::Success, Status::Failure});
  f.script("D", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "check:C start:D check:C halt:D");
}

TEST_CASE("WhileDoElse: a running condition neither ticks nor halts the branches",
          "[tree][while]") {
  Fixture f;
  load(f, "<WhileDoElse><Act name=\"C\"/><Act name=\"D\"/></WhileDoElse>");
  f.script("C", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "start:C run:C");
}

TEST_CASE("WhileDoElse: a stateful condition keeps its stale result while a branch runs",
          "[tree][while]") {
  Fixture f;
  load(f, "<WhileDoElse><Act name=\"C\"/><Act name=\"D\"/><Act name=\"E\"/></WhileDoElse>");
  f.script("C", {Status::Success, Status::Failure});
  f.script("D", {Status::Running});
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Running);  // C holds SUCCESS: not started again, D keeps running
  CHECK(f.journal.str() == "start:C start:D run:D");
}

TEST_CASE("WhileDoElse: a skipped condition is a run-time error that fails the node",
          "[tree][while][error]") {
  Fixture f;
  load(f, "<WhileDoElse><Check name=\"C\"/><Act name=\"D\"/></WhileDoElse>");
  f.script("C", {Status::Skipped});
  libero::test::ErrorLog log;
  f.ctx.trace = &log;
  CHECK(f.tick() == Status::Failure);
  CHECK_THAT(log.text, Catch::Contains("the condition of WhileDoElse was skipped"));
}

namespace {
const char* kSwitch =
    "<Switch3 variable=\"{mode}\" case_1=\"1\" case_2=\"kick\" case_3=\"2.5\">"
    "<Act name=\"One\"/><Act name=\"Kick\"/><Act name=\"Half\"/><Act name=\"Default\"/></Switch3>";
}

TEST_CASE("Switch ticks the first matching case", "[tree][switch]") {
  Fixture f;
  load(f, kSwitch);
  const SlotId mode = f.schema.find("mode");
  f.blackboard->set<std::string>(mode, "kick");
  f.tick();
  f.blackboard->set<std::int64_t>(mode, 1);
  f.tick();
  f.blackboard->set<double>(mode, 2.5);
  f.tick();
  f.blackboard->set<std::string>(mode, "01");  // whole-text integer 1
  f.tick();
  CHECK(f.journal.str() == "start:Kick start:One start:Half start:One");
}

TEST_CASE("Switch: no match, or an unwritten variable, runs the default child", "[tree][switch]") {
  Fixture f;
  load(f, kSwitch);
  f.tick();  // mode never written
  f.blackboard->set<std::string>(f.schema.find("mode"), " 1");
  f.tick();
  CHECK(f.journal.str() == "start:Default start:Default");
}

TEST_CASE("Switch: doubles match within 1.1920929e-7", "[tree][switch]") {
  Fixture f;
  load(f, kSwitch);
  f.blackboard->set<double>(f.schema.find("mode"), 2.5000001);
  f.tick();
  f.blackboard->set<double>(f.schema.find("mode"), 2.5001);
  f.tick();
  CHECK(f.journal.str() == "start:Half start:Default");
}

TEST_CASE("Switch is reactive: a new match halts the running child", "[tree][switch][halt]") {
  Fixture f;
  load(f, kSwitch);
  const SlotId mode = f.schema.find("mode");
  f.script("Kick", {Status::Running});
  f.blackboard->set<std::string>(mode, "kick");
  CHECK(f.tick() == Status::Running);
  f.blackboard->set<std::string>(mode, "other");
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:Kick halt:Kick start:Default");
}

TEST_CASE("Switch passes a skipped child through", "[tree][switch][skip]") {
  Fixture f;
  load(f,
       "<Switch2 variable=\"a\" case_1=\"a\" case_2=\"b\"><Check "
       "name=\"A\"/><Act/><Act/></Switch2>");
  f.script("A", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
}

TEST_CASE("Switch needs exactly K+1 children at load time", "[tree][switch][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt(
      "\n<Switch2 variable=\"a\" case_1=\"a\" case_2=\"b\"><Act/><Act/></Switch2>")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:2:1") &&
                               Catch::Contains("'Switch2' takes 3 to 3 children, found 2"));
}

TEST_CASE("Switch: every case port is required", "[tree][switch][load][difference]") {
  Fixture f;
  CHECK_FALSE(f.load(
      libero::test::bt("\n<Switch2 variable=\"a\" case_1=\"a\"><Act/><Act/><Act/></Switch2>")));
  CHECK_THAT(f.diag.str(), Catch::Contains("test.xml:2:1") &&
                               Catch::Contains("missing the required port 'case_2'"));
}

TEST_CASE("Switch6 has six cases", "[tree][switch]") {
  Fixture f;
  load(f,
       "<Switch6 variable=\"6\" case_1=\"1\" case_2=\"2\" case_3=\"3\" case_4=\"4\" case_5=\"5\" "
       "case_6=\"6\">"
       "<Act/><Act/><Act/><Act/><Act/><Act name=\"Six\"/><Act/></Switch6>");
  f.tick();
  CHECK(f.journal.str() == "start:Six");
}
