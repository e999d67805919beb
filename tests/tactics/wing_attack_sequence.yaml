# The Tribots attacker (trees/attacker_strategy.xml) with every skill mocked: the intentions
# follow Patrol -> ApproachBall -> WingAttack (DribbleAlongTouchline -> TurnToMiddle -> Kick)
# -> Patrol as the scripted world gives the robot the ball, the touchline run ends, a passing
# position comes up and the ball is kicked away.
scenario: wing attack runs dribble, turn and kick, then patrols again
run: {behavior: ../../trees/attacker_strategy.xml}
rate: 10
duration: 7
world:
  self: [0.0, -2.5, 0.0]
script:
  - {tick: 0, set: {has_ball: false, good_pass: false}}
  - {at: 1.0, set: {ball: [1.0, -2.6]}}
  - {at: 2.0, set: {has_ball: true}}
  - {at: 4.0, set: {good_pass: true}}
  - {at: 4.2, set: {has_ball: false, good_pass: false, ball_seen: false}}
mocks:
  - {skill: HasBall, kind: condition, result: "has_ball and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: GoodPassingPosition, kind: condition, result: "good_pass and 'success' or 'failure'"}
  - {skill: DribbleAlongTouchline, result: "state_time >= 1.0 and 'success' or 'running'"}
  - {skill: TurnToMiddle, result: [RUNNING]}
  - {skill: Kick, result: [RUNNING, RUNNING, SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: Patrol, result: [RUNNING]}
expect:
  - {at: 0.5, intention: {arbitrator: AttackerStrategy, is: Patrol}}
  - {at: 1.5, intention: {arbitrator: AttackerStrategy, is: ApproachBall}}
  - {at: 2.5, intention: {arbitrator: AttackerStrategy, is: WingAttack}}
  - {at: 2.5, active: "*/DribbleAlongTouchline"}
  - {eventually: {after: 2.5, within: 3.5, active: "*/TurnToMiddle"}}
  - {eventually: {after: 3.5, within: 4.4, active: "AttackerStrategy/WingAttack/*Kick"}}
  - {at: 5.0, intention: {arbitrator: AttackerStrategy, is: Patrol}}
  - {mock: Kick, called: 3}
  - {mock: DribbleAlongTouchline, called: ">= 10"}
  - {always: {within: 1.9, not_active: "*/WingAttack"}}
