# The attacker never sees the ball: it patrols the whole time and never approaches.
scenario: attacker patrols while the ball is unseen
run: {behavior: ../../trees/attacker_strategy.xml}
mocks:
  - {skill: HasBall, kind: condition, result: [FAILURE]}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: GoodPassingPosition, kind: condition, result: [FAILURE]}
  - {skill: DribbleAlongTouchline, result: [RUNNING]}
  - {skill: TurnToMiddle, result: [RUNNING]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: Patrol, result: [RUNNING]}
duration: 3
expect:
  - {always: {intention: {arbitrator: AttackerStrategy, is: Patrol}}}
  - {never: {active: "*/ApproachBall"}}
  - {mock: Patrol, called: 90}
