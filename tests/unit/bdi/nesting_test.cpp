// Arbitrators nest: an option whose body is an arbitrator and that writes no invoke/commit uses
// the child's generic invocation and commitment.
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

// Plan is a sequence referenced as a <SubTree>; it has no conditions of its own in Main.
const char* kNested = R"(
<Arbitrator ID="Main" policy="priority">
  <Option name="Plan"><SubTree ID="Plan"/></Option>
  <Option name="Idle" invoke="true"><Act name="Wait"/></Option>
</Arbitrator>
<Arbitrator ID="Plan" policy="sequence">
  <Option name="First"><Invoke><Check name="I1"/></Invoke><Act name="B1"/></Option>
  <Option name="Second"><Invoke><Check name="I2"/></Invoke><Act name="B2"/></Option>
</Arbitrator>)";

}  // namespace

TEST_CASE("nesting: an arbitrator option without conditions uses the child's generic invocation",
          "[bdi][nesting]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(kNested), "Main"));
  f.ctx.trace = &trace;
  set(f, "I1", false);
  set(f, "I2", true);
  returns(f, "Wait", Status::Running);
  returns(f, "B1", Status::Running);
  returns(f, "B2", Status::Running);
  f.tick();
  CHECK(f.root().detail() == "Idle");  // eq. 10: the sequence's invocation is its first stage's
  set(f, "I1", true);
  f.tick();
  CHECK(f.root().detail() == "Plan");
  CHECK(trace.str() == "Main: - -> Idle, Main: Idle -> Plan, Plan: - -> First");
}

TEST_CASE("nesting: ... and the child's generic commitment (eq. 11) until the sequence ends",
          "[bdi][nesting]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(kNested), "Main"));
  f.ctx.trace = &trace;
  set(f, "I1", true);
  set(f, "I2", true);
  returns(f, "Wait", Status::Running);
  returns(f, "B1", Status::Success);
  returns(f, "B2", Status::Success);
  f.tick();  // Plan/First
  set(f, "I1", false);
  f.tick();  // First ended; Second's invocation holds: the sequence stays committed
  CHECK(trace.intentions() == "Plan First Second");
  f.tick();  // Second ended, no further stage: Plan's commitment is false, Main drops it
  CHECK(f.root().detail() == "Idle");
  CHECK(trace.str() ==
        "Main: - -> Plan, Plan: - -> First, Plan: First -> Second, Main: Plan -> Idle, Plan: "
        "Second -> -");
  CHECK(f.journal.count("start:Wait") == 1);  // Main did not lose a cycle
}

TEST_CASE("nesting: a finish_plan child is still interrupted by its parent", "[bdi][nesting]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(
  <Arbitrator ID="Main" policy="priority">
    <Option name="Referee"><Invoke><Check name="Whistle"/></Invoke><Act name="Stop"/></Option>
    <Option name="Penalty" invoke="true">
      <Arbitrator policy="finish_plan">
        <Option name="Left" invoke="true" commit="true"><Act name="KickLeft"/></Option>
      </Arbitrator>
    </Option>
  </Arbitrator>)"),
                 "Main"));
  set(f, "Whistle", false);
  returns(f, "KickLeft", Status::Running);
  f.tick();
  CHECK(f.journal.count("start:KickLeft") == 1);
  set(f, "Whistle", true);
  f.tick();
  CHECK(f.root().detail() == "Referee");
  CHECK(f.journal.count("halt:KickLeft") == 1);  // the child's body lost control with it
}

TEST_CASE(
    "nesting: an inline arbitrator is named after its option; an explicit invoke overrides the "
    "generic one",
    "[bdi][nesting]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(R"(
  <Arbitrator ID="Main" policy="priority">
    <Option name="Attack"><Invoke><Check name="Go"/></Invoke>
      <Arbitrator policy="priority"><Option name="Run" invoke="true"><Act name="R"/></Option></Arbitrator>
    </Option>
    <Option name="Rest" invoke="true"><Act name="Z"/></Option>
  </Arbitrator>)"),
                 "Main"));
  f.ctx.trace = &trace;
  set(f, "Go", false);
  returns(f, "R", Status::Running);
  returns(f, "Z", Status::Running);
  f.tick();
  CHECK(f.root().detail() == "Rest");  // the child's generic invocation (Run: true) is not used
  set(f, "Go", true);
  f.tick();
  CHECK(trace.str() == "Main: - -> Rest, Main: Rest -> Attack, Attack: - -> Run");
  set(f, "Go", false);
  f.tick();  // commit omitted: the child's generic commitment (Run's invocation holds)
  CHECK(f.root().detail() == "Attack");
}

TEST_CASE(
    "nesting: a parent's question and the child's tick evaluate each condition once per cycle",
    "[bdi][nesting]") {
  Fixture f;
  REQUIRE(f.load(doc(kNested), "Main"));
  set(f, "I1", true);
  returns(f, "B1", Status::Running);
  f.tick();
  // Main asks Plan's invocation (which needs I1), then ticks Plan, which selects with I1 again.
  CHECK(f.journal.count("check:I1") == 1);
  CHECK(f.root().detail() == "Plan");
}

TEST_CASE("nesting: an arbitrator can be the root behaviour's subtree in a behaviour tree",
          "[bdi][nesting]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(
  <BehaviorTree ID="Tree"><Sequence><Act name="Before"/><SubTree ID="Plan"/></Sequence></BehaviorTree>
  <Arbitrator ID="Plan" policy="sequence">
    <Option name="Only" invoke="true"><Act name="B"/></Option>
  </Arbitrator>)"),
                 "Tree"));
  CHECK(f.tick() == Status::Running);  // B ran (SUCCESS), the arbitrator reports RUNNING
  CHECK(f.tick() == Status::Success);  // the sequence completed: the tree succeeds
  CHECK(f.journal.str() == "start:Before start:B");  // the Sequence resumed at its running child
}
