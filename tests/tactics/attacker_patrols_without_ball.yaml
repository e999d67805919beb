# The attacker never knows where the ball is: it patrols (searches) the whole time and never
# approaches.
scenario: attacker patrols while the ball is unknown
run: {behavior: ../../trees/attacker_strategy.xml}
mocks:
  - {skill: HasBall, kind: condition, result: [FAILURE]}
  - {skill: BallKnown, kind: condition, result: "ball_known and 'success' or 'failure'"}
  - {skill: LeadsAttack, kind: condition, result: [SUCCESS]}
  - {skill: InShootingRange, kind: condition, result: [FAILURE]}
  - {path: "*/DribbleAlongTouchline/*", result: [RUNNING]}
  - {path: "*/TurnToMiddle/*", result: [RUNNING]}
  - {skill: AlignToKick, result: [SUCCESS]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: ScanForBall, result: [RUNNING]}
  - {skill: UtilityPosition, result: [RUNNING]}
  - {skill: LookAtBall, result: [RUNNING]}
duration: 3
expect:
  - {always: {intention: {arbitrator: AttackerStrategy, is: Patrol}}}
  - {always: {active: "*/Patrol/SearchBall/ScanForBall"}}
  - {never: {active: "*/ApproachBall"}}
  - {mock: ScanForBall, called: 90}
