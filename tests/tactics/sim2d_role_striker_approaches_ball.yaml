# On sim2d the striker's walk brings it to a ball 1.5 m away.
scenario: shipped striker reaches a far ball on sim2d
run: {role: ../../roles/striker.yaml}
physics: sim2d
world:
  number: 3
  self: [-1.5, -0.5, 0.5]
  ball: [0.0, 0.0]
duration: 9
expect:
  - {eventually: {within: 9, blackboard: {key: ball_distance, is: "< 0.35"}}}
  - {never: {within: 2, motion: kick}}
