# On sim2d a fallen striker gets up (it takes the simulator's get-up time) and then plays.
scenario: shipped striker gets up on sim2d, then plays
run: {role: ../../roles/striker.yaml}
physics: sim2d
world:
  number: 3
  self: [0.0, 0.0, 0.0]
  ball: [1.0, 0.0]
  fallen: true
duration: 7
expect:
  - {at: 0.1, motion: special}
  - {at: 0.1, active: "*/Fallen/CheckAndStandUp"}
  - {eventually: {within: 6, blackboard: {key: fallen, is: false}}}
  - {eventually: {within: 7, active: "*/TacticalApproach/*"}}
