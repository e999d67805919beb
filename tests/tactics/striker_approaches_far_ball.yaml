# The ball is seen but 2 m away: the striker walks to it and does not shoot.
scenario: striker approaches a far ball instead of shooting
run: {behavior: trees/striker_mini.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.0, 0.5]
mocks:
  - {skill: BallInRange, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: Kick, result: [SUCCESS], motion: {kick: goal}}
  - {skill: ApproachBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: SearchBall, result: [RUNNING]}
duration: 2
expect:
  - {always: {active: "*/Chase/ApproachBall"}}
  - {never: {motion: kick}}
  - {at: 1.0, motion: walk_to}
  - {mock: Kick, called: 0}
  - {mock: BallInRange, called: ">= 60"}
