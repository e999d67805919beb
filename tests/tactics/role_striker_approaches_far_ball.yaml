# Far from the opponent goal the striker chases the ball (TacticalApproach): it walks, and
# neither kicks from afar nor searches.
scenario: shipped striker approaches a far ball
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [-2.0, -1.0, 0.0]
  ball: [0.0, 0.5]
duration: 2
expect:
  - {always: {active: "*/TacticalApproach/ApproachBall"}}
  - {always: {after: 0.1, motion: walk}}
  - {never: {motion: kick}}
  - {always: {not_active: "*/PrecisionAttack/*"}}
