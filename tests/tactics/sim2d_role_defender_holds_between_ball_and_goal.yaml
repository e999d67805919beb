# On sim2d: a teammate is at the ball in our half, so the defender does not go for it; it
# moves between the ball and its own goal (toward the ball's side, goal side of the ball).
scenario: shipped defender moves between ball and goal on sim2d
run: {role: ../../roles/defender.yaml}
physics: sim2d
world:
  number: 2
  self: [-2.5, -0.5, 0.8]
  ball: [-1.0, 1.5]
  teammates: [[-0.8, 1.5, 3.14]]
duration: 8
expect:
  - {eventually: {within: 8, blackboard: {key: self_y, is: "> 0.5"}}}
  - {always: {blackboard: {key: self_x, is: "< -1.2"}}}
  - {never: {motion: kick}}
  - {always: {not_active: "*/Clearing/*"}}
