// The arbitrator as a Behavior: gain and loose control, halt, the status mapping, the default
// commitment, condition nodes and entries, <Update>, detail() and hot-reload adoption.
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

#include <functional>

using namespace libero;
using namespace libero::test;

namespace {

const char* kTwo = R"(<Arbitrator ID="Main" policy="priority">
  <Option name="A"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option>
  <Option name="B" invoke="true"><Act name="BodyB"/></Option>
</Arbitrator>)";

struct Two {
  Fixture f;
  RecordingTrace trace;
  Two() {
    REQUIRE(f.load(doc(kTwo)));
    f.ctx.trace = &trace;
    set(f, "CA", false);
    returns(f, "BodyA", Status::Running);
    returns(f, "BodyB", Status::Running);
  }
};

// What a reload does for unchanged nodes: each new node adopts the state of its old twin.
void adoptAll(Behavior& fresh, Behavior& old) {
  REQUIRE(fresh.adoptState(old));
  REQUIRE(fresh.children().size() == old.children().size());
  for (std::size_t i = 0; i < fresh.children().size(); ++i)
    adoptAll(*fresh.children()[i], *old.children()[i]);
}

}  // namespace

TEST_CASE("gain control: the body's first tick after it becomes the intention starts it afresh",
          "[bdi][control]") {
  Two t;
  t.f.tick();  // B
  set(t.f, "CA", true);
  t.f.tick();  // A
  set(t.f, "CA", false);
  returns(t.f, "BodyA", Status::Success);
  t.f.tick();  // A ends
  t.f.tick();  // B again: started anew, not resumed
  CHECK(t.f.journal.str() ==
        "check:CA start:BodyB check:CA halt:BodyB start:BodyA run:BodyA check:CA start:BodyB");
}

TEST_CASE(
    "loose control: the old body is halted before the new body's first tick, in the same tick",
    "[bdi][control]") {
  Two t;
  t.f.tick();
  set(t.f, "CA", true);
  t.f.journal.events.clear();
  t.f.tick();
  CHECK(t.f.journal.str() == "check:CA halt:BodyB start:BodyA");
}

TEST_CASE("halt: halting the arbitrator halts the intention's body and clears the intention",
          "[bdi][control]") {
  Two t;
  t.f.tick();
  t.f.root().halt(t.f.ctx);
  CHECK(t.f.journal.count("halt:BodyB") == 1);
  CHECK(t.f.root().detail().empty());
  CHECK(t.f.root().status() == Status::Idle);
  CHECK(t.trace.str() == "Main: - -> B, Main: B -> -");
  CHECK(t.trace.lastReason() == "arbitrator halted");
  t.f.tick();
  CHECK(t.f.journal.count("start:BodyB") == 2);  // a fresh start
}

TEST_CASE("status: RUNNING while an intention is active, whatever its body returns",
          "[bdi][status]") {
  Two t;
  returns(t.f, "BodyB", Status::Failure);
  CHECK(t.f.tick() == Status::Running);
  returns(t.f, "BodyB", Status::Success);
  CHECK(t.f.tick() == Status::Running);
}

TEST_CASE("status: a body that finishes while its option stays committed is restarted next tick",
          "[bdi][status]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="finish_plan">
    <Option name="A" invoke="true" commit="true"><Act name="BodyA"/></Option></Arbitrator>)")));
  returns(f, "BodyA", Status::Failure);
  f.tick();
  f.tick();
  CHECK(f.journal.str() == "start:BodyA start:BodyA");
  CHECK(f.root().detail() == "A");
}

TEST_CASE("default commit: true iff the body's last tick returned RUNNING", "[bdi][commit]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="finish_plan">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option>
    <Option name="B" invoke="true"><Act name="BodyB"/></Option></Arbitrator>)")));
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  set(f, "CA", true);
  returns(f, "BodyA", Status::Running);
  f.tick();
  set(f, "CA", false);
  f.tick();
  CHECK(a.detail() == "A");  // RUNNING last tick: committed
  returns(f, "BodyA", Status::Failure);
  f.tick();
  CHECK(a.detail() == "A");
  f.tick();  // FAILURE last tick: not committed
  CHECK(a.detail() == "B");
}

TEST_CASE("condition nodes: SUCCESS means true; a RUNNING condition is false and is halted",
          "[bdi][conditions]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="priority">
    <Option name="A"><Invoke><Act name="Slow"/></Invoke><Act name="BodyA"/></Option>
    <Option name="B" invoke="true"><Act name="BodyB"/></Option></Arbitrator>)")));
  returns(f, "Slow", Status::Running);
  f.tick();
  CHECK(f.root().detail() == "B");
  CHECK(f.journal.str() == "start:Slow halt:Slow start:BodyB");
  returns(f, "Slow", Status::Success);
  f.tick();
  CHECK(f.root().detail() == "A");
}

TEST_CASE("conditions: {key} reads a bool entry, false while never written", "[bdi][conditions]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="priority">
    <Option name="A" invoke="{go}"><Act name="BodyA"/></Option>
    <Option name="B" invoke="true"><Act name="BodyB"/></Option></Arbitrator>)")));
  f.tick();
  CHECK(f.root().detail() == "B");
  f.blackboard->set(f.schema.find("go"), true);
  f.tick();
  CHECK(f.root().detail() == "A");
}

TEST_CASE("conditions: each condition is evaluated at most once per cycle", "[bdi][conditions]") {
  Two t;
  auto& a = dynamic_cast<Arbitrator&>(t.f.root());
  CHECK(a.invocation(t.f.ctx));  // a parent asking before the tick
  CHECK(a.commitment(t.f.ctx));
  t.f.tick();
  CHECK(t.f.journal.count("check:CA") == 1);
}

TEST_CASE("update: <Update> behaviours run once every cycle, intention or not", "[bdi][update]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="priority">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Update><Act name="TrackA"/></Update><Act name="BodyA"/></Option>
    <Option name="B" invoke="true"><Update><Act name="TrackB"/></Update><Act name="BodyB"/></Option></Arbitrator>)")));
  set(f, "CA", false);
  returns(f, "BodyB", Status::Running);
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  a.invocation(f.ctx);  // the parent's question runs the updates of this cycle first
  f.tick();
  f.tick();
  CHECK(f.journal.str() ==
        "start:TrackA start:TrackB check:CA start:BodyB start:TrackA start:TrackB check:CA "
        "run:BodyB");
}

TEST_CASE("detail: the current intention's name", "[bdi][trace]") {
  Two t;
  CHECK(t.f.root().detail().empty());
  t.f.tick();
  CHECK(t.f.root().detail() == "B");
}

TEST_CASE("adoptState: an unchanged reload keeps the intention", "[bdi][reload]") {
  Two t;
  set(t.f, "CA", true);
  t.f.tick();
  t.f.tick();
  REQUIRE(t.f.root().detail() == "A");
  auto fresh = t.f.program->instantiate();
  adoptAll(*fresh, t.f.root());
  CHECK(fresh->detail() == "A");
  t.f.journal.events.clear();
  set(t.f, "CA", false);
  t.trace.changes.clear();
  fresh->tick(t.f.ctx);  // A's body is RUNNING: committed, continued without a new start
  CHECK(t.f.journal.str() == "run:BodyA");
  CHECK(t.trace.changes.empty());
}

TEST_CASE("adoptState: a changed option list starts fresh", "[bdi][reload]") {
  Two t;
  t.f.tick();
  Fixture g;
  REQUIRE(g.load(doc(R"(<Arbitrator ID="Main" policy="priority">
    <Option name="X" invoke="true"><Act/></Option><Option name="B" invoke="true"><Act/></Option></Arbitrator>)")));
  CHECK_FALSE(g.root().adoptState(t.f.root()));
}

TEST_CASE("option name: defaults to the body's name", "[bdi][trace]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="priority">
    <Option invoke="true"><Act name="Patrol"/></Option></Arbitrator>)")));
  f.tick();
  CHECK(f.root().detail() == "Patrol");
}
