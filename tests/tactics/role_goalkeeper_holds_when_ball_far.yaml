# A ball far away in the opponent half: the keeper holds its goal (Hold/GoalkeeperPosition,
# a walk target) and does not go for the ball.
scenario: shipped goalkeeper holds the goal while the ball is far
run: {role: ../../roles/goalkeeper.yaml}
world:
  number: 1
  self: [-4.2, 0.0, 0.0]
  ball: [2.0, -1.0]
duration: 2
expect:
  - {always: {active: "*/Hold/GoalkeeperPosition"}}
  - {always: {not_active: "*/Clearing/*"}}
  - {never: {motion: kick}}
