# An explicit override beats every tuner: walk.max_speed stays 0.35 although Pressing is on.
scenario: parameter override beats the tuners
run: {behavior: trees/striker_mini.xml, tactics: ../../roles/tactics.yaml}
params: {walk.max_speed: 0.35}
flags: {isDesperate: true}
mocks:
  - {skill: BallInRange, kind: condition, result: [FAILURE]}
  - {skill: BallSeen, kind: condition, result: [FAILURE]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [RUNNING]}
  - {skill: SearchBall, result: [RUNNING]}
ticks: 2
expect:
  - {always: {param: {name: walk.max_speed, is: 0.35}}}
  - {at_end: {param: {name: striker.shoot_distance, is: 4.0}}}
  - {always: {active: "*/BallSearch"}}
