# A teammate is right at the ball and leads the attack: the striker does not chase the ball
# too; it takes an open position (CooperativePlay/UtilityPosition) and watches the ball.
scenario: shipped striker supports a teammate who leads the attack
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [-1.0, -1.5, 0.0]
  ball: [1.0, 0.5]
  teammates: [[0.8, 0.5, 0.0]]
duration: 1
expect:
  - {always: {active: "*/CooperativePlay/*/UtilityPosition"}}
  - {always: {not_active: "*/TacticalApproach/*"}}
  - {never: {motion: kick}}
