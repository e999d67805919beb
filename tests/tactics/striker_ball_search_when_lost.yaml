# The striker chases the ball; at 1 s the ball disappears: it falls back to searching.
scenario: ball search when the ball is lost
run: {behavior: trees/striker_mini.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.0, 0.0]
script:
  - {at: 1.0, set: {ball_seen: false}}
mocks:
  - {skill: BallInRange, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: SearchBall, result: [RUNNING], motion: {velocity: [0, 0, 0.8]}}
duration: 3
expect:
  - {always: {within: 0.9, not_active: "*/BallSearch"}}
  - {eventually: {after: 1.0, within: 1.1, active: "*/BallSearch"}}
  - {always: {after: 1.1, active: "StrikerMini/Play/BallSearch"}}
  - {at_end: {motion: walk}}
  - {at_end: {status: running}}
