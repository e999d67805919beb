# The ball is right in front of the striker: it shoots toward the opponent goal at once.
scenario: striker shoots when aligned in range
run: {behavior: trees/striker_mini.xml}
world:
  self: [2.5, 0.0, 0.0]
  ball: [2.8, 0.0]
  opponents: [[3.5, 0.5, 3.14]]
mocks:
  - {skill: BallInRange, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: Kick, result: [RUNNING, RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: ApproachBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: SearchBall, result: [RUNNING], motion: {velocity: [0, 0, 0.8]}}
duration: 1
expect:
  - {eventually: {within: 0.2, kick: {direction: goal, tolerance_deg: 10}}}
  - {at: 0.0, active: "*/PrecisionAttack/*"}
  - {always: {not_active: "*/BallSearch"}}
  - {mock: Kick, called: ">= 1"}
  - {never: {motion: walk}}
