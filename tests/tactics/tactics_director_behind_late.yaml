# No forced flag: behind 0:1 with two minutes left, the director sets isDesperate by itself
# and the defender line moves up to 1.5 m.
scenario: defender line moves up when the opponent leads late
run: {behavior: trees/striker_mini.xml, tactics: ../../roles/tactics.yaml}
world:
  ball: [-1.0, 0.0]
  score: [0, 1]
  time_left: 120
mocks:
  - {skill: BallInRange, kind: condition, result: [FAILURE]}
  - {skill: BallSeen, kind: condition, result: [SUCCESS]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: SearchBall, result: [RUNNING]}
duration: 1
expect:
  - {eventually: {within: 0.1, param: {name: defender.line_x, is: 1.5}}}
  - {at_end: {blackboard: {key: isDesperate, is: true}}}
