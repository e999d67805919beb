// The example of the reference, with the paper's skill names (tests/tactics/trees/
// paper_attacker.xml), must reproduce the paper's run
// Patrol -> ApproachBall -> WingAttack/DribbleAlongTouchline -> TurnToMiddle -> Kick -> Patrol.
// Stand-ins with the paper's names are scripted here; the shipped trees/attacker_strategy.xml
// binds real skills and is checked by tests/tactics/wing_attack_sequence.yaml.
#include <catch2/catch.hpp>

#include "bdi/arbitrator.hpp"
#include "bdi_support.hpp"

#include <fstream>
#include <sstream>

using namespace libero;
using namespace libero::test;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void addStandIns(Fixture& f) {
  for (const char* a : {"DribbleAlongTouchline", "TurnToMiddle", "Kick", "ApproachBall", "Patrol"})
    f.addTestAction(a);
  for (const char* c : {"HasBall", "BallSeen", "GoodPassingPosition"}) f.addTestCondition(c);
}

// Drives the run of the paper with scripted conditions and skills.
void playTheRun(Fixture& f) {
  for (const char* a : {"DribbleAlongTouchline", "TurnToMiddle", "Kick", "ApproachBall", "Patrol"})
    returns(f, a, Status::Running);
  set(f, "HasBall", false);
  set(f, "BallSeen", false);
  set(f, "GoodPassingPosition", false);
  f.tick();
  f.tick();  // patrolling
  set(f, "BallSeen", true);
  f.tick();
  f.tick();                 // approaching
  set(f, "HasBall", true);  // ball reached
  f.tick();
  f.tick();
  set(f, "HasBall", false);  // dribbling; the sequence's commitment keeps WingAttack
  f.tick();
  returns(f, "DribbleAlongTouchline", Status::Success);  // point in the opponent half reached
  f.tick();
  f.tick();  // turning
  f.tick();
  set(f, "GoodPassingPosition", true);
  f.tick();                             // TurnToMiddle is interruptible: Kick
  returns(f, "Kick", Status::Success);  // kicked
  set(f, "BallSeen", false);
  f.tick();
  f.tick();  // WingAttack's commitment is false: Patrol again
}

}  // namespace

TEST_CASE("attacker example: the paper's strategy reproduces the paper's sequence of intentions",
          "[bdi][example]") {
  Fixture f;
  addStandIns(f);
  REQUIRE(f.load(readFile(LIBERO_SOURCE_DIR "/tests/tactics/trees/paper_attacker.xml")));
  INFO(f.diag.str());
  RecordingTrace trace;
  f.ctx.trace = &trace;
  playTheRun(f);
  CHECK(trace.intentions() ==
        "Patrol ApproachBall WingAttack DribbleAlongTouchline TurnToMiddle Kick Patrol");
  CHECK(trace.str() ==
        "AttackerStrategy: - -> Patrol, AttackerStrategy: Patrol -> ApproachBall, "
        "AttackerStrategy: ApproachBall -> WingAttack, WingAttack: - -> DribbleAlongTouchline, "
        "WingAttack: DribbleAlongTouchline -> TurnToMiddle, WingAttack: TurnToMiddle -> Kick, "
        "AttackerStrategy: WingAttack -> Patrol, WingAttack: Kick -> -");
  REQUIRE(trace.changes.size() == 8);
  CHECK(trace.changes[1].reason ==
        "ApproachBall: invoke became true (higher priority than Patrol)");
  CHECK(trace.changes[2].reason ==
        "WingAttack: invoke became true (higher priority than ApproachBall)");
  CHECK(trace.changes[4].reason ==
        "DribbleAlongTouchline: commit became false; next stage TurnToMiddle: invoke is true");
  CHECK(trace.changes[5].reason ==
        "TurnToMiddle is interruptible; next stage Kick: invoke became true");
  CHECK(trace.changes[6].reason ==
        "WingAttack: commit became false; Patrol: invoke is true (highest priority)");
  // Every change of intention halted the old body before the new one started.
  CHECK(f.journal.count("halt:Patrol") == 1);
  CHECK(f.journal.count("halt:ApproachBall") == 1);
  CHECK(f.journal.count("halt:TurnToMiddle") == 1);
  CHECK(f.journal.count("start:Patrol") == 2);
  CHECK(f.root().detail() == "Patrol");
}

TEST_CASE("attacker example: the Lua form gives the same run", "[bdi][example][lua]") {
  if (!scriptsAvailable()) {
    WARN("scripts are not available in this build: Lua-form test not run");
    return;
  }
  Fixture f;
  addStandIns(f);
  // The conditions as Lua expressions over world entries the test writes.
  for (const char* key : {"has_ball", "ball_seen", "good_passing_position"})
    f.schema.declare(key, ValueType::Bool, Scope::World);
  REQUIRE(f.load(doc(R"(
  <Arbitrator ID="AttackerStrategy" policy="priority">
    <Option name="WingAttack" invoke="has_ball">
      <Arbitrator policy="sequence">
        <Option name="DribbleAlongTouchline" invoke="true"><DribbleAlongTouchline/></Option>
        <Option name="TurnToMiddle" invoke="true" interruptible="true"><TurnToMiddle/></Option>
        <Option name="Kick" invoke="good_passing_position"><Kick/></Option>
      </Arbitrator>
    </Option>
    <Option name="ApproachBall" invoke="ball_seen"><ApproachBall/></Option>
    <Option name="Patrol" invoke="true"><Patrol/></Option>
  </Arbitrator>)")));
  RecordingTrace trace;
  f.ctx.trace = &trace;
  auto put = [&](const char* key, bool v) { f.blackboard->set(f.schema.find(key), v); };
  for (const char* a : {"DribbleAlongTouchline", "TurnToMiddle", "Kick", "ApproachBall", "Patrol"})
    returns(f, a, Status::Running);
  put("has_ball", false), put("ball_seen", false), put("good_passing_position", false);
  f.tick();
  put("ball_seen", true);
  f.tick();
  put("has_ball", true);
  f.tick();
  put("has_ball", false);
  returns(f, "DribbleAlongTouchline", Status::Success);
  f.tick();
  f.tick();
  put("good_passing_position", true);
  f.tick();
  returns(f, "Kick", Status::Success);
  put("ball_seen", false);
  f.tick();
  f.tick();
  CHECK(trace.intentions() ==
        "Patrol ApproachBall WingAttack DribbleAlongTouchline TurnToMiddle Kick Patrol");
}
