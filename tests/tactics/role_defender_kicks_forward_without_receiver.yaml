# The same situation without a teammate to pass to: the defender plays the ball forward
# toward the opponent goal (PassOrKick/KickForward).
scenario: shipped defender kicks forward when nobody is free
run: {role: ../../roles/defender.yaml}
world:
  number: 2
  self: [-2.0, 0.0, 0.0]
  ball: [-1.77, 0.0]
duration: 1.5
expect:
  - {eventually: {within: 1.0, kick: {direction: goal, tolerance_deg: 15}}}
