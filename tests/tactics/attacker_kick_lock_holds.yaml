# Once the wing attack's Kick stage has started it is committed while the kick runs: losing
# the passing position mid-kick does not interrupt it (kick lock).
scenario: kick lock holds while the kick runs
run: {behavior: ../../trees/attacker_strategy.xml}
rate: 10
world:
  ball: [1.0, -2.6]
script:
  - {tick: 0, set: {has_ball: true, good_pass: false}}
  - {at: 1.5, set: {good_pass: true}}
  - {at: 1.7, set: {good_pass: false}}
mocks:
  - {skill: HasBall, kind: condition, result: "has_ball and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: [SUCCESS]}
  - {skill: GoodPassingPosition, kind: condition, result: "good_pass and 'success' or 'failure'"}
  - {skill: DribbleAlongTouchline, result: "ticks >= 10 and 'success' or 'running'"}
  - {skill: TurnToMiddle, result: [RUNNING]}
  - {skill: Kick, result: [RUNNING, RUNNING, RUNNING, RUNNING, RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: Patrol, result: [RUNNING]}
duration: 2.5
expect:
  - {at: 1.5, active: "*/Kick"}
  - {always: {after: 1.5, within: 1.95, active: "*/Kick"}}
  - {mock: Kick, called: ">= 6"}
