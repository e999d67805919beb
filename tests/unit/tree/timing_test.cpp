// Timeout, Delay and Sleep on the platform clock (docs/trees.md; BT.CPP §3, §4.6). Time is
// advanced by hand through f.ctx.time (seconds).
#include "tree_test_support.hpp"

using namespace libero;
using libero::test::Fixture;
using libero::test::load;

TEST_CASE("Timeout passes the child's result through before the deadline", "[tree][timeout]") {
  Fixture f;
  load(f, "<Timeout msec=\"100\"><Act name=\"A\"/></Timeout>");
  f.script("A", {Status::Running, Status::Success});
  f.ctx.time = 10.0;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 10.05;
  CHECK(f.tick() == Status::Success);
}

TEST_CASE(
    "Timeout: at the first tick at or after the deadline the child is halted and the node fails",
    "[tree][timeout][halt]") {
  Fixture f;
  load(f, "<Timeout msec=\"100\"><Act name=\"A\"/></Timeout>");
  f.script("A", {Status::Running});
  f.ctx.time = 1.0;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 1.099;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 1.1;
  CHECK(f.tick() == Status::Failure);
  CHECK(f.journal.str() == "start:A run:A halt:A");
}

TEST_CASE("Timeout: the timer starts at each activation", "[tree][timeout]") {
  Fixture f;
  load(f, "<Timeout msec=\"100\"><Act name=\"A\"/></Timeout>");
  f.script("A", {Status::Running, Status::Success, Status::Running});
  f.ctx.time = 0.0;
  f.tick();
  f.ctx.time = 0.05;
  CHECK(f.tick() == Status::Success);
  f.ctx.time = 0.12;  // past the first activation's deadline, but a new activation starts now
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 0.2;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 0.22;
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("Timeout: msec=0 means no timeout", "[tree][timeout]") {
  Fixture f;
  load(f, "<Timeout msec=\"0\"><Act name=\"A\"/></Timeout>");
  f.script("A", {Status::Running});
  f.tick();
  f.ctx.time = 1e6;
  CHECK(f.tick() == Status::Running);
}

TEST_CASE("Timeout: a halt cancels the timer", "[tree][timeout][halt]") {
  Fixture f;
  load(f, "<Timeout msec=\"100\"><Act name=\"A\"/></Timeout>");
  f.script("A", {Status::Running});
  f.tick();
  f.root().halt(f.ctx);
  f.ctx.time = 5.0;
  CHECK(f.tick() == Status::Running);  // new timer from 5.0
  CHECK(f.journal.str() == "start:A halt:A start:A");
}

TEST_CASE("Timeout: a skipped child leaves the timer running", "[tree][timeout][skip]") {
  Fixture f;
  load(f, "<Timeout msec=\"100\"><Check name=\"A\"/></Timeout>");
  f.script("A", {Status::Skipped});
  CHECK(f.tick() == Status::Skipped);
  f.ctx.time = 0.1;
  CHECK(f.tick() == Status::Failure);
}

TEST_CASE("Timeout: a negative or non-numeric msec is a load error", "[tree][timeout][load]") {
  Fixture f;
  CHECK_FALSE(f.load(libero::test::bt("\n<Timeout msec=\"-5\"><Act/></Timeout>")));
  CHECK_THAT(f.diag.str(),
             Catch::Contains("test.xml:2:") && Catch::Contains("must not be negative"));
  Fixture g;
  CHECK_FALSE(g.load(libero::test::bt("\n<Timeout msec=\"abc\"><Act/></Timeout>")));
  CHECK_THAT(g.diag.str(),
             Catch::Contains("test.xml:2:") && Catch::Contains("'abc' is not a valid int"));
}

TEST_CASE("Delay returns RUNNING without ticking the child until delay_msec have passed",
          "[tree][delay]") {
  Fixture f;
  load(f, "<Delay delay_msec=\"200\"><Act name=\"A\"/></Delay>");
  f.ctx.time = 3.0;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 3.1;
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str().empty());
  f.ctx.time = 3.2;
  CHECK(f.tick() == Status::Success);
  CHECK(f.journal.str() == "start:A");
}

TEST_CASE("Delay: 0 ms still returns RUNNING on the first tick", "[tree][delay]") {
  Fixture f;
  load(f, "<Delay delay_msec=\"0\"><Act name=\"A\"/></Delay>");
  CHECK(f.tick() == Status::Running);
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Delay: after the wait the child is ticked every tick; completion restarts the wait",
          "[tree][delay]") {
  Fixture f;
  load(f, "<Delay delay_msec=\"100\"><Act name=\"A\"/></Delay>");
  f.script("A", {Status::Running, Status::Success});
  f.tick();
  f.ctx.time = 0.1;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 0.15;
  CHECK(f.tick() == Status::Success);
  CHECK(f.tick() == Status::Running);  // a new activation waits again
  CHECK(f.journal.str() == "start:A run:A");
}

TEST_CASE("Delay: a halt resets the wait and halts the child", "[tree][delay][halt]") {
  Fixture f;
  load(f, "<Delay delay_msec=\"100\"><Act name=\"A\"/></Delay>");
  f.script("A", {Status::Running});
  f.tick();
  f.ctx.time = 0.1;
  f.tick();
  f.root().halt(f.ctx);
  CHECK(f.tick() == Status::Running);
  CHECK(f.journal.str() == "start:A halt:A");
}

TEST_CASE("Sleep: RUNNING until msec have passed, then SUCCESS", "[tree][sleep]") {
  Fixture f;
  load(f, "<Sleep msec=\"50\"/>");
  f.ctx.time = 2.0;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 2.049;
  CHECK(f.tick() == Status::Running);
  f.ctx.time = 2.05;
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Sleep: msec=0 succeeds in the same tick", "[tree][sleep]") {
  Fixture f;
  load(f, "<Sleep msec=\"0\"/>");
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Sleep: a halt cancels the wait", "[tree][sleep][halt]") {
  Fixture f;
  load(f, "<Sleep msec=\"50\"/>");
  f.tick();
  f.root().halt(f.ctx);
  f.ctx.time = 0.06;
  CHECK(f.tick() == Status::Running);  // started again at 0.06
  f.ctx.time = 0.11;
  CHECK(f.tick() == Status::Success);
}

TEST_CASE("Timer deadlines tolerate clock rounding from summed dt", "[tree][sleep]") {
  Fixture f;
  load(f, "<Sleep msec=\"300\"/>");
  f.ctx.time = 0;
  f.tick();
  for (int i = 0; i < 3; ++i) f.ctx.time += 0.1;  // 0.30000000000000004 or 0.29999999999999999
  CHECK(f.tick() == Status::Success);
}
