# On sim2d a ball in the keeper's penalty area is cleared: the keeper kicks it out of the
# danger zone and no goal falls.
scenario: shipped goalkeeper clears the ball out of its penalty area on sim2d
run: {role: ../../roles/goalkeeper.yaml}
physics: sim2d
world:
  number: 1
  self: [-4.1, 0.2, 0.0]
  ball: [-3.5, 0.4]
duration: 8
expect:
  - {eventually: {within: 6, motion: kick}}
  - {eventually: {within: 8, blackboard: {key: ball_x, is: "> -2.0"}}}
  - {never: {goal: conceded}}
