# Forcing the director flag isDesperate turns the Finishing and Pressing tuners on
# (roles/tactics.yaml): the striker shoots from 4 m and walks as fast as allowed.
scenario: desperate tactics raise shooting distance and speed
run: {behavior: trees/striker_mini.xml, tactics: ../../roles/tactics.yaml}
flags: {isDesperate: true}
world:
  ball: [1.0, 0.0]
mocks:
  - {skill: BallInRange, kind: condition, result: [FAILURE]}
  - {skill: BallSeen, kind: condition, result: [SUCCESS]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: SearchBall, result: [RUNNING]}
ticks: 3
expect:
  - {at_end: {param: {name: striker.shoot_distance, is: 4.0}}}
  - {at_end: {param: {name: walk.max_speed, is: 0.5}}}
  - {at_end: {param: {name: defender.line_x, is: 1.5}}}
