# On sim2d a penalized robot stands off the field: it never commands a walk, and nothing
# scores. The field player runs on the real skills.
scenario: penalized robot does not move (sim2d)
run: {behavior: ../../trees/nao2012_field_player.xml}
physics: sim2d
world:
  number: 2
  self: [0.0, -3.0, 1.57]
  ball: [0.0, 0.0]
  penalized: true
duration: 5
expect:
  - {never: {motion: walk}}
  - {always: {after: 0.1, state: {machine: FieldPlayer, is: penalized}}}
  - {at_end: {blackboard: {key: penalized, is: true}}}
