# On sim2d the keeper stands far out of its goal while the ball is in the opponent half: it
# walks back to its line in front of the goal.
scenario: shipped goalkeeper returns to its goal on sim2d
run: {role: ../../roles/goalkeeper.yaml}
physics: sim2d
world:
  number: 1
  self: [-3.0, -0.8, 0.0]
  ball: [1.5, 0.0]
duration: 10
expect:
  - {eventually: {within: 10, blackboard: {key: self_x, is: "< -3.8"}}}
  - {never: {motion: kick}}
  - {always: {not_active: "*/Clearing/*"}}
