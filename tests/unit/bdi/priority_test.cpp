// Highest priority first: A_t = {o | invoc_o} ∪ {i_{t-1} | commit_{i_{t-1}}}, i_t = the
// highest-priority element of A_t (docs/arbitrators.md, "priority").
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

const char* kThree = R"(<Arbitrator ID="Main" policy="priority">
  <Option name="A"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option>
  <Option name="B"><Invoke><Check name="CB"/></Invoke><Act name="BodyB"/></Option>
  <Option name="C" invoke="true"><Act name="BodyC"/></Option>
</Arbitrator>)";

struct Three {
  Fixture f;
  RecordingTrace trace;
  Three() {
    REQUIRE(f.load(doc(kThree)));
    f.ctx.trace = &trace;
    set(f, "CA", false);
    set(f, "CB", false);
    for (const char* b : {"BodyA", "BodyB", "BodyC"}) returns(f, b, Status::Running);
  }
};

}  // namespace

TEST_CASE("priority: i_t is the highest-priority option whose invocation holds",
          "[bdi][priority]") {
  Three t;
  CHECK(t.f.tick() == Status::Running);
  CHECK(t.f.root().detail() == "C");
  set(t.f, "CB", true);
  t.f.tick();
  CHECK(t.f.root().detail() == "B");
  CHECK(t.trace.str() == "Main: - -> C, Main: C -> B");
  CHECK(t.trace.lastReason() == "B: invoke became true (higher priority than C)");
}

TEST_CASE("priority: a higher option interrupts a committed intention", "[bdi][priority]") {
  Three t;
  set(t.f, "CB", true);
  t.f.tick();  // B, running, so committed
  t.f.tick();
  set(t.f, "CA", true);
  t.f.journal.events.clear();
  t.f.tick();
  CHECK(t.f.root().detail() == "A");
  // Loose control of B (halt) comes before A's first tick (gain control), in the same tick.
  CHECK(t.f.journal.str() == "check:CA halt:BodyB start:BodyA");
}

TEST_CASE("priority: A_t keeps the intention while its commitment holds", "[bdi][priority]") {
  Three t;
  set(t.f, "CB", true);
  t.f.tick();
  set(t.f, "CB", false);  // invocation false, but B's body is RUNNING: committed (default commit)
  t.f.tick();
  CHECK(t.f.root().detail() == "B");
  returns(t.f, "BodyB", Status::Success);
  t.f.tick();  // B's body succeeds: still the intention this tick
  CHECK(t.f.root().detail() == "B");
  t.f.tick();  // commit (body's last tick RUNNING) is false now, invoke false: C
  CHECK(t.f.root().detail() == "C");
  CHECK(t.trace.lastReason() == "B: commit became false; C: invoke is true (highest priority)");
}

TEST_CASE("priority: an option whose invocation holds stays the intention after its body ends",
          "[bdi][priority]") {
  Three t;
  set(t.f, "CB", true);
  returns(t.f, "BodyB", Status::Success);
  t.f.tick();
  t.f.tick();
  // B stayed the intention (no change traced); its finished body was restarted.
  CHECK(t.trace.str() == "Main: - -> B");
  CHECK(t.f.journal.count("start:BodyB") == 2);
}

TEST_CASE("priority: the arbitrator's invocation is OR invoc_o", "[bdi][priority][generic]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="Main" policy="priority">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Act/></Option>
    <Option name="B"><Invoke><Check name="CB"/></Invoke><Act/></Option></Arbitrator>)")));
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  set(f, "CA", false);
  set(f, "CB", false);
  CHECK_FALSE(a.invocation(f.ctx));
  ++f.ctx.cycle;
  set(f, "CB", true);
  CHECK(a.invocation(f.ctx));
}

TEST_CASE("priority: the arbitrator's commitment is OR invoc_o OR commit of the intention",
          "[bdi][priority][generic]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="Main" policy="priority">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Commit><Check name="KA"/></Commit><Act/></Option>
    <Option name="B"><Invoke><Check name="CB"/></Invoke><Act/></Option></Arbitrator>)")));
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  set(f, "CA", true);
  set(f, "CB", false);
  set(f, "KA", true);
  f.tick();  // A is the intention
  set(f, "CA", false);
  CHECK(a.commitment(f.ctx));  // commit_A
  ++f.ctx.cycle;
  set(f, "KA", false);
  CHECK_FALSE(a.commitment(f.ctx));
  ++f.ctx.cycle;
  set(f, "CB", true);
  CHECK(a.commitment(f.ctx));  // invoc_B
}

TEST_CASE("priority: an empty applicable set fails and drops the intention",
          "[bdi][priority][status]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="Main" policy="priority">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option></Arbitrator>)")));
  f.ctx.trace = &trace;
  set(f, "CA", true);
  returns(f, "BodyA", Status::Success);
  CHECK(f.tick() == Status::Running);  // the body's SUCCESS does not end the arbitrator
  set(f, "CA", false);
  CHECK(f.tick() == Status::Failure);
  CHECK(f.root().detail().empty());
  CHECK(trace.str() == "Main: - -> A, Main: A -> -");
  CHECK(trace.lastReason() == "A: commit became false; no option's invoke is true");
}
