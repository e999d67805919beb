# The Tribots attacker (trees/attacker_strategy.xml) with its skills mocked: the intentions
# follow Patrol -> ApproachBall -> WingAttack (DribbleAlongTouchline -> TurnToMiddle -> Kick)
# -> Patrol as the scripted world gives the robot the ball, the ball reaches the touchline
# stage's point in the opponent half (x = 2 m), a passing position comes up and the ball is
# kicked away. The stages' commitments are the tree's own Lua conditions, not mocks.
scenario: wing attack runs dribble, turn and kick, then patrols again
run: {behavior: ../../trees/attacker_strategy.xml}
rate: 10
duration: 7
world:
  self: [0.0, -2.5, 0.0]
script:
  - {tick: 0, set: {has_ball: false, good_pass: false}}
  - {at: 1.0, set: {ball: [0.2, -2.5]}}
  - {at: 2.0, set: {has_ball: true}}
  - {at: 3.0, set: {self: [1.9, -2.4, 0.0], ball: [2.1, -2.4]}}
  - {at: 4.0, set: {good_pass: true}}
  - {at: 4.2, set: {has_ball: false, good_pass: false, ball_seen: false}}
mocks:
  - {skill: HasBall, kind: condition, result: "has_ball and 'success' or 'failure'"}
  - {skill: BallKnown, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: LeadsAttack, kind: condition, result: [SUCCESS]}
  - {skill: InShootingRange, kind: condition, result: "good_pass and 'success' or 'failure'"}
  - {path: "*/DribbleAlongTouchline/*", result: [RUNNING]}
  - {path: "*/TurnToMiddle/*", result: [RUNNING]}
  - {skill: AlignToKick, result: [SUCCESS]}
  - {skill: Kick, result: [RUNNING, RUNNING, SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: ScanForBall, result: [RUNNING]}
  - {skill: UtilityPosition, result: [RUNNING]}
  - {skill: LookAtBall, result: [RUNNING]}
expect:
  - {at: 0.5, intention: {arbitrator: AttackerStrategy, is: Patrol}}
  - {at: 1.5, intention: {arbitrator: AttackerStrategy, is: ApproachBall}}
  - {at: 2.5, intention: {arbitrator: AttackerStrategy, is: WingAttack}}
  - {at: 2.5, active: "*/DribbleAlongTouchline/RightTouchline"}
  - {always: {after: 2.1, within: 2.9, active: "*/DribbleAlongTouchline"}}
  - {eventually: {after: 3.0, within: 3.3, active: "*/TurnToMiddle"}}
  - {eventually: {after: 4.0, within: 4.2, active: "AttackerStrategy/WingAttack/*Kick"}}
  - {at: 5.0, intention: {arbitrator: AttackerStrategy, is: Patrol}}
  - {mock: Kick, called: 3}
  - {mock: "*/DribbleAlongTouchline/*", called: ">= 9"}
  - {always: {within: 1.9, not_active: "*/WingAttack"}}
