# A role parameter moves the defender: with the ball in the opponent half the defender holds
# the line defender.line_x; raised to -0.5 it walks up to it from deep in its half (after
# finding the ball: it starts without a ball estimate).
scenario: shipped defender holds a raised defensive line (defender.line_x) on sim2d
run: {role: ../../roles/defender.yaml}
physics: sim2d
params: {defender.line_x: -0.5}
world:
  number: 2
  self: [-2.5, 0.0, 0.0]
  ball: [2.0, 0.0]
  teammates: [[1.8, 0.6, -1.57]]
duration: 9
expect:
  - {eventually: {within: 9, blackboard: {key: self_x, is: "> -1.0"}}}
  - {always: {blackboard: {key: self_x, is: "< 0"}}}
  - {eventually: {within: 3, active: "*/OffTheBall/*"}}
