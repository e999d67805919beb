# The counterpart of role_striker_shoot_distance_param: with the role's own shooting distance
# a ball 3.5 m from the goal is chased (TacticalApproach), not shot at with precision.
scenario: shipped striker chases a ball 3.5 m from the goal with its default shoot distance
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [0.5, 0.0, 0.0]
  ball: [1.0, 0.0]
duration: 1
expect:
  - {always: {active: "*/TacticalApproach/*"}}
  - {always: {not_active: "*/PrecisionAttack/*"}}
