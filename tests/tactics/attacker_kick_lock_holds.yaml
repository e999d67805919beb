# Once the wing attack's Kick stage has started it is committed while the kick runs: losing
# the passing position mid-kick does not interrupt it (kick lock). The ball is past the
# touchline stage's point (x = 2 m), so the sequence goes on to TurnToMiddle at once.
scenario: kick lock holds while the kick runs
run: {behavior: ../../trees/attacker_strategy.xml}
rate: 10
world:
  self: [2.5, -1.0, 0.5]
  ball: [2.7, -0.9]
script:
  - {tick: 0, set: {has_ball: true, good_pass: false}}
  - {at: 1.5, set: {good_pass: true}}
  - {at: 1.7, set: {good_pass: false}}
mocks:
  - {skill: HasBall, kind: condition, result: "has_ball and 'success' or 'failure'"}
  - {skill: BallKnown, kind: condition, result: [SUCCESS]}
  - {skill: LeadsAttack, kind: condition, result: [SUCCESS]}
  - {skill: InShootingRange, kind: condition, result: "good_pass and 'success' or 'failure'"}
  - {path: "*/DribbleAlongTouchline/*", result: [RUNNING]}
  - {path: "*/TurnToMiddle/*", result: [RUNNING]}
  - {skill: AlignToKick, result: [SUCCESS]}
  - {skill: Kick, result: [RUNNING, RUNNING, RUNNING, RUNNING, RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: ScanForBall, result: [RUNNING]}
  - {skill: UtilityPosition, result: [RUNNING]}
  - {skill: LookAtBall, result: [RUNNING]}
duration: 2.5
expect:
  - {at: 0.0, active: "*/DribbleAlongTouchline"}
  - {at: 0.3, active: "*/TurnToMiddle"}
  - {at: 1.5, active: "*/Kick"}
  - {always: {after: 1.5, within: 1.95, active: "*/Kick"}}
  - {mock: Kick, called: ">= 6"}
