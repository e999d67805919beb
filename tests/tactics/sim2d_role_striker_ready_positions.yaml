# Game state Ready on sim2d: the striker walks from the opponent half back into its own half
# (its kick-off position) and stops there.
scenario: shipped striker walks into its own half in Ready on sim2d
run: {role: ../../roles/striker.yaml}
physics: sim2d
world:
  number: 3
  self: [0.8, 1.2, 3.14]
  ball: [0.0, 0.0]
  game_state: ready
duration: 10
expect:
  - {eventually: {within: 10, blackboard: {key: self_x, is: "< -0.5"}}}
  - {never: {motion: kick}}
  - {never: {active: "*/TacticalApproach/*"}}
