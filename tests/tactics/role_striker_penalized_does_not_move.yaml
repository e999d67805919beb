# A penalized striker does nothing, even with the ball right in front of it.
scenario: shipped striker does not move while penalized
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [2.8, 0.0, 0.0]
  ball: [3.03, 0.0]
  penalized: true
duration: 2
expect:
  - {always: {active: "*/GameControl/Penalized*"}}
  - {never: {motion: walk}}
  - {never: {motion: kick}}
  - {always: {not_active: "*/PrecisionAttack/*"}}
