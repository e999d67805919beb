# The shipped striker with its real skills: the ball lies in front of it, close to the goal.
# It approaches, aligns and kicks toward the goal at once (PrecisionAttack), no search.
scenario: shipped striker shoots when aligned in range
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [2.8, 0.0, 0.0]
  ball: [3.03, 0.0]
duration: 1
expect:
  - {eventually: {within: 0.5, kick: {direction: goal, tolerance_deg: 10}}}
  - {at: 0, active: "*/PrecisionAttack/*"}
  - {always: {not_active: "*/TacticalApproach/*"}}
  - {always: {not_active: "*/BallSearch/*"}}
