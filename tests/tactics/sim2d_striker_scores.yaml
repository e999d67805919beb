# A micro-match on sim2d: the mocked striker walks behind the ball and kicks it at the goal;
# with one still opponent off the line of the shot, the goal falls within 20 s.
scenario: striker scores on sim2d
run: {behavior: trees/striker_mini.xml}
physics: sim2d
seed: 3
world:
  number: 3
  self: [1.5, 0.8, -0.6]
  ball: [2.5, 0.0]
  opponents: [[4.4, 1.2, 3.14]]
mocks:
  - {skill: BallInRange, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_age < 1 and 'success' or 'failure'"}
  - {skill: Kick, result: [RUNNING, SUCCESS], motion: {kick: goal, strength: 0.9}}
  - {skill: ApproachBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: SearchBall, result: [RUNNING], motion: {velocity: [0, 0, 0.8]}}
duration: 20
expect:
  - {eventually: {within: 20, goal: scored}}
  - {eventually: {within: 10, kick: {direction: goal, tolerance_deg: 10}}}
