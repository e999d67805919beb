# Game state Ready: the striker walks to its kick-off position instead of playing the ball.
scenario: shipped striker walks to its kick-off position in Ready
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [1.0, 2.5, 3.14]
  ball: [0.0, 0.0]
  game_state: ready
duration: 1
expect:
  - {always: {active: "*/Ready/*/WalkToKickoff"}}
  - {always: {motion: walk}}
  - {always: {not_active: "*/TacticalApproach/*"}}
