// Sequence: eq. 9-12 of the reference, and Libero's skippable stages (docs/arbitrators.md).
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

using namespace libero;
using namespace libero::test;

namespace {

// Three stages; stage k has invocation Ik and commitment Kk (scripted Check nodes) and body Bk.
std::string stages(const std::string& a1, const std::string& a2 = "", const std::string& a3 = "") {
  auto stage = [](int k, const std::string& attrs) {
    const std::string n = std::to_string(k);
    return "<Option name=\"S" + n + "\" " + attrs + "><Invoke><Check name=\"I" + n +
           "\"/></Invoke><Commit><Check name=\"K" + n + "\"/></Commit><Act name=\"B" + n +
           "\"/></Option>";
  };
  return doc("<Arbitrator ID=\"Seq\" policy=\"sequence\">" + stage(1, a1) + stage(2, a2) +
             stage(3, a3) + "</Arbitrator>");
}

struct Seq {
  Fixture f;
  RecordingTrace trace;
  explicit Seq(const std::string& xml) {
    REQUIRE(f.load(xml));
    f.ctx.trace = &trace;
    for (const char* c : {"I1", "I2", "I3", "K1", "K2", "K3"}) set(f, c, false);
    for (const char* b : {"B1", "B2", "B3"}) returns(f, b, Status::Running);
  }
  Arbitrator& arb() { return dynamic_cast<Arbitrator&>(f.root()); }
  std::string at() { return f.root().detail(); }
};

}  // namespace

TEST_CASE("sequence eq. 9: a stage is kept while its commitment holds", "[bdi][sequence]") {
  Seq s(stages(""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  set(s.f, "I2", true);  // the next stage is ready, but stage 1 is not interruptible
  for (int i = 0; i < 3; ++i) CHECK(s.f.tick() == Status::Running);
  CHECK(s.at() == "S1");
}

TEST_CASE(
    "sequence eq. 9: when the commitment ends, the next stage follows if its invocation holds",
    "[bdi][sequence]") {
  Seq s(stages(""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  set(s.f, "K1", false);
  set(s.f, "I2", true);
  s.f.tick();
  CHECK(s.at() == "S2");
  CHECK(s.trace.lastReason() == "S1: commit became false; next stage S2: invoke is true");
  CHECK(s.f.journal.count("halt:B1") == 1);
}

TEST_CASE("sequence eq. 9: a next stage whose invocation is false ends the sequence with FAILURE",
          "[bdi][sequence][status]") {
  Seq s(stages(""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  set(s.f, "K1", false);
  CHECK(s.f.tick() == Status::Failure);
  CHECK(s.at().empty());
  CHECK(s.trace.lastReason() ==
        "S1: commit became false; next stage S2: invoke is false: sequence ends");
}

TEST_CASE("sequence eq. 9: after the last stage the sequence ends with SUCCESS",
          "[bdi][sequence][status]") {
  Seq s(stages(""));
  for (const char* c : {"I1", "I2", "I3"}) set(s.f, c, true);
  s.f.tick();  // S1 (K1 false: it ends at the next tick)
  s.f.tick();  // S2
  s.f.tick();  // S3
  CHECK(s.at() == "S3");
  CHECK(s.f.tick() == Status::Success);
  CHECK(s.trace.intentions() == "S1 S2 S3");
  CHECK(s.trace.lastReason() == "S3: commit became false; no further stage: sequence complete");
}

TEST_CASE("sequence eq. 10: its invocation is that of the first stage; it always starts there",
          "[bdi][sequence][generic]") {
  Seq s(stages(""));
  set(s.f, "I2", true);
  CHECK_FALSE(s.arb().invocation(s.f.ctx));
  CHECK(s.f.tick() == Status::Failure);  // does not start at S2
  set(s.f, "I1", true);
  CHECK(s.arb().invocation(s.f.ctx));
  s.f.tick();
  CHECK(s.at() == "S1");
  // Halted in the middle, it starts at the first stage again.
  s.f.tick();
  CHECK(s.at() == "S2");
  s.f.root().halt(s.f.ctx);
  s.f.tick();
  CHECK(s.at() == "S1");
}

TEST_CASE("sequence eq. 11: its commitment is commit of the stage OR invoc of the next stage",
          "[bdi][sequence][generic]") {
  Seq s(stages(""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  CHECK(s.arb().commitment(s.f.ctx));  // K1
  ++s.f.ctx.cycle;
  set(s.f, "K1", false);
  CHECK_FALSE(s.arb().commitment(s.f.ctx));
  ++s.f.ctx.cycle;
  set(s.f, "I2", true);
  CHECK(s.arb().commitment(s.f.ctx));  // I2
}

TEST_CASE(
    "sequence eq. 12: an interruptible stage is left as soon as the next stage's invocation holds",
    "[bdi][sequence]") {
  Seq s(stages("interruptible=\"true\""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  CHECK(s.at() == "S1");
  set(s.f, "I2", true);  // still committed to S1
  s.f.tick();
  CHECK(s.at() == "S2");
  CHECK(s.trace.lastReason() == "S1 is interruptible; next stage S2: invoke became true");
}

TEST_CASE("skippable: a skippable stage whose invocation is false is passed over in the same cycle",
          "[bdi][sequence][skippable]") {
  Seq s(stages("", "skippable=\"true\""));
  set(s.f, "I1", true);
  s.f.tick();
  set(s.f, "I3", true);  // I2 false, S2 skippable: S3 at once
  s.f.journal.events.clear();
  s.f.tick();
  CHECK(s.at() == "S3");
  CHECK(s.f.journal.count("start:B2") == 0);
  CHECK(s.f.journal.count("start:B3") == 1);
  CHECK(s.trace.lastReason() ==
        "S1: commit became false; next stage S3: invoke is true (skipped S2: skippable, invoke "
        "false)");
}

TEST_CASE("skippable: a skippable stage whose invocation holds runs",
          "[bdi][sequence][skippable]") {
  Seq s(stages("", "skippable=\"true\""));
  set(s.f, "I1", true);
  s.f.tick();
  set(s.f, "I2", true);
  set(s.f, "I3", true);
  s.f.tick();
  CHECK(s.at() == "S2");
}

TEST_CASE("skippable: a non-skippable stage whose invocation is false still ends the sequence",
          "[bdi][sequence][skippable]") {
  Seq s(stages("", "skippable=\"true\""));
  set(s.f, "I1", true);
  s.f.tick();
  CHECK(s.f.tick() == Status::Failure);  // S2 skipped, S3 not invoked and not skippable
  CHECK(s.trace.lastReason() ==
        "S1: commit became false; next stage S3: invoke is false: sequence ends");
}

TEST_CASE("skippable: trailing skippable stages whose invocations are false complete the sequence",
          "[bdi][sequence][skippable]") {
  Seq s(stages("", "skippable=\"true\"", "skippable=\"true\""));
  set(s.f, "I1", true);
  s.f.tick();
  CHECK(s.f.tick() == Status::Success);
  CHECK(s.trace.lastReason() ==
        "S1: commit became false; no further stage: sequence complete (skipped S2, S3: skippable, "
        "invoke false)");
}

TEST_CASE("skippable: a skippable first stage lets the sequence start at a later stage",
          "[bdi][sequence][skippable][generic]") {
  Seq s(stages("skippable=\"true\""));
  set(s.f, "I2", true);
  CHECK(s.arb().invocation(s.f.ctx));
  s.f.tick();
  CHECK(s.at() == "S2");
  CHECK(s.trace.lastReason() == "S2: invoke is true (skipped S1: skippable, invoke false)");
}

TEST_CASE("skippable + interruptible: an interruptible stage looks ahead past skippable stages",
          "[bdi][sequence][skippable]") {
  Seq s(stages("interruptible=\"true\"", "skippable=\"true\""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  set(s.f, "I3", true);  // I2 false, S2 skippable: S3's invocation interrupts S1
  s.f.tick();
  CHECK(s.at() == "S3");
  CHECK(s.trace.lastReason() ==
        "S1 is interruptible; next stage S3: invoke became true (skipped S2: skippable, invoke "
        "false)");
}

TEST_CASE("skippable + interruptible: the look-ahead stops at a non-skippable stage",
          "[bdi][sequence][skippable]") {
  Seq s(stages("interruptible=\"true\""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  set(s.f, "I3", true);  // S2 is not skippable and not invoked: S1 is not interrupted
  s.f.tick();
  CHECK(s.at() == "S1");
}

TEST_CASE("skippable + interruptible: only skippable stages left do not interrupt",
          "[bdi][sequence][skippable]") {
  Seq s(stages("interruptible=\"true\"", "skippable=\"true\"", "skippable=\"true\""));
  set(s.f, "I1", true);
  set(s.f, "K1", true);
  s.f.tick();
  s.f.tick();
  CHECK(s.at() == "S1");  // the end of the sequence is not a next stage
}

TEST_CASE(
    "sequence eq. 11 with skippable stages: the next stage is the first invoked one past skippable "
    "stages",
    "[bdi][sequence][skippable][generic]") {
  Seq s(stages("", "skippable=\"true\""));
  set(s.f, "I1", true);
  s.f.tick();
  ++s.f.ctx.cycle;
  CHECK_FALSE(s.arb().commitment(s.f.ctx));
  ++s.f.ctx.cycle;
  set(s.f, "I3", true);
  CHECK(s.arb().commitment(s.f.ctx));
}
