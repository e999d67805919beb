// Utility: the applicable option with the highest utility; the intention is replaced only by an
// option whose utility exceeds its own by more than the margin.
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

const char* kChoice = R"(<Arbitrator ID="Choose" policy="utility" margin="0.2">
  <Option name="Pass" invoke="true" utility="{u_pass}"><Act name="DoPass"/></Option>
  <Option name="Shoot" invoke="{can_shoot}" utility="{u_shoot}"><Act name="DoShoot"/></Option>
  <Option name="Hold" invoke="true" utility="0.1"><Act name="DoHold"/></Option>
</Arbitrator>)";

struct Choice {
  Fixture f;
  RecordingTrace trace;
  SlotId pass, shoot, canShoot;
  Choice() {
    REQUIRE(f.load(doc(kChoice)));
    f.ctx.trace = &trace;
    pass = f.schema.find("u_pass");
    shoot = f.schema.find("u_shoot");
    canShoot = f.schema.find("can_shoot");
    for (const char* b : {"DoPass", "DoShoot", "DoHold"}) returns(f, b, Status::Running);
    utilities(0.5, 0.0, true);
  }
  void utilities(double p, double s, bool can) {
    f.blackboard->set(pass, p);
    f.blackboard->set(shoot, s);
    f.blackboard->set(canShoot, can);
  }
};

}  // namespace

TEST_CASE("utility: the applicable option with the highest utility becomes the intention",
          "[bdi][utility]") {
  Choice c;
  c.f.tick();
  CHECK(c.f.root().detail() == "Pass");
  CHECK(c.trace.lastReason() == "Pass: invoke is true (highest utility)");
}

TEST_CASE("utility: margin — no switch unless another option is better by more than the margin",
          "[bdi][utility]") {
  Choice c;
  c.f.tick();
  c.utilities(0.5, 0.7, true);  // better by exactly the margin: keep
  c.f.tick();
  CHECK(c.f.root().detail() == "Pass");
  c.utilities(0.5, 0.71, true);
  c.f.tick();
  CHECK(c.f.root().detail() == "Shoot");
  CHECK(c.trace.lastReason() ==
        "Shoot: utility 0.71 exceeds Pass's 0.5 by more than the margin 0.2");
  c.utilities(0.6, 0.71, true);  // Pass is better again, but not by the margin: no chattering
  c.f.tick();
  CHECK(c.f.root().detail() == "Shoot");
}

TEST_CASE("utility: an option that is not applicable is not chosen whatever its utility",
          "[bdi][utility]") {
  Choice c;
  c.utilities(0.5, 9.0, false);
  c.f.tick();
  CHECK(c.f.root().detail() == "Pass");
}

TEST_CASE("utility: an intention that is no longer applicable is replaced without the margin",
          "[bdi][utility]") {
  Choice c;
  c.utilities(0.0, 0.9, true);
  c.f.tick();
  CHECK(c.f.root().detail() == "Shoot");
  returns(c.f, "DoShoot", Status::Success);
  c.utilities(0.0, 0.9, false);
  c.f.tick();  // body ends; still the intention this tick
  c.f.tick();  // commit and invoke false: best of the rest (Hold 0.1 beats Pass 0.0)
  CHECK(c.f.root().detail() == "Hold");
}
