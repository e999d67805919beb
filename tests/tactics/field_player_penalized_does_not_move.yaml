# A penalized field player stands: the penalized state, never a walk or a kick, although the
# ball lies right in front of it.
scenario: penalized robot does not move (field player)
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [0.0, -3.0, 1.57]
  ball: [0.5, 0.0]
  penalized: true
duration: 5
expect:
  - {never: {motion: walk}}
  - {never: {motion: kick}}
  - {always: {state: {machine: FieldPlayer, is: penalized}}}
  - {never: {active: "*/ApproachBall"}}
