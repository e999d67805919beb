# A mock by node path: every skill under Chase is replaced, the rest by name.
scenario: path mocks replace the skills under a subtree
run: {behavior: trees/striker_mini.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.0, 0.0]
mocks:
  - {path: "*/Chase/Approach*", result: [RUNNING]}
  - {skill: BallInRange, kind: condition, result: [FAILURE]}
  - {skill: BallSeen, kind: condition, result: [SUCCESS]}
  - {skill: Kick, result: [SUCCESS]}
  - {skill: ApproachBall, result: [SUCCESS]}
  - {skill: SearchBall, result: [RUNNING]}
ticks: 10
expect:
  - {always: {active: "*/Chase/ApproachBall"}}
  - {mock: "*/Chase/Approach*", called: 10}
  - {mock: ApproachBall, called: 0}
