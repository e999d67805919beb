# A role parameter changes the decision: with striker.shoot_distance raised to 4 m the striker
# goes for the precise shot (PrecisionAttack) from 3.5 m, where the default chases and plays
# the ball forward (role_striker_approaches_far_ball).
scenario: shipped striker shoots from further out with a larger striker.shoot_distance
run: {role: ../../roles/striker.yaml}
params: {striker.shoot_distance: 4.0}
world:
  number: 3
  self: [0.5, 0.0, 0.0]
  ball: [1.0, 0.0]
duration: 1
expect:
  - {always: {active: "*/PrecisionAttack/*"}}
  - {always: {not_active: "*/TacticalApproach/*"}}
  - {at_end: {param: {name: striker.shoot_distance, is: 4.0}}}
