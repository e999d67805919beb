// Finish plan: i_t = i_{t-1} if commit_{i_{t-1}}, else the highest-priority element of A_t.
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {
const char* kPenalty = R"(<Arbitrator ID="Penalty" policy="finish_plan">
  <Option name="Left"><Invoke><Check name="GoLeft"/></Invoke><Act name="KickLeft"/></Option>
  <Option name="Right" invoke="true"><Act name="KickRight"/></Option>
</Arbitrator>)";
}

TEST_CASE("finish_plan: a committed intention is not interrupted by a higher option",
          "[bdi][finish_plan]") {
  Fixture f;
  RecordingTrace trace;
  REQUIRE(f.load(doc(kPenalty)));
  f.ctx.trace = &trace;
  set(f, "GoLeft", false);
  returns(f, "KickRight", Status::Running);
  f.tick();
  CHECK(f.root().detail() == "Right");
  set(f, "GoLeft", true);
  f.tick();
  f.tick();
  CHECK(f.root().detail() == "Right");  // priority would have switched to Left here
  CHECK(f.journal.count("halt:KickRight") == 0);
  returns(f, "KickRight", Status::Success);
  f.tick();  // the kick ends: commitment false on the next tick
  f.tick();
  CHECK(f.root().detail() == "Left");
  CHECK(trace.str() == "Penalty: - -> Right, Penalty: Right -> Left");
  CHECK(trace.lastReason() ==
        "Right: commit became false; Left: invoke is true (highest priority)");
}

TEST_CASE("finish_plan: while committed, no invocation is evaluated", "[bdi][finish_plan]") {
  Fixture f;
  REQUIRE(f.load(doc(kPenalty)));
  set(f, "GoLeft", false);
  returns(f, "KickRight", Status::Running);
  f.tick();
  f.journal.events.clear();
  f.tick();
  CHECK(f.journal.str() == "run:KickRight");
}

TEST_CASE("finish_plan: the arbitrator's invocation and commitment are those of priority",
          "[bdi][finish_plan][generic]") {
  Fixture f;
  REQUIRE(f.load(doc(R"(<Arbitrator ID="M" policy="finish_plan">
    <Option name="A"><Invoke><Check name="CA"/></Invoke><Act name="BodyA"/></Option></Arbitrator>)")));
  auto& a = dynamic_cast<Arbitrator&>(f.root());
  set(f, "CA", true);
  returns(f, "BodyA", Status::Running);
  CHECK(a.invocation(f.ctx));
  f.tick();
  set(f, "CA", false);
  CHECK(a.commitment(f.ctx));  // the body is RUNNING: commit_A holds
  returns(f, "BodyA", Status::Success);
  f.tick();
  CHECK_FALSE(a.commitment(f.ctx));
  CHECK_FALSE(a.invocation(f.ctx));
}
