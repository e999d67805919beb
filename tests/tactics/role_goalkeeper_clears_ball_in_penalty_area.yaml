# The ball lies in front of the goal, inside the penalty area: the keeper clears it
# (Clearing) and kicks it away from the goal, never toward it.
scenario: shipped goalkeeper clears a ball in the penalty area
run: {role: ../../roles/goalkeeper.yaml}
world:
  number: 1
  self: [-4.0, 0.0, 0.0]
  ball: [-3.77, 0.0]
duration: 1.5
expect:
  - {at: 0, active: "*/Clearing/*"}
  - {eventually: {within: 1.0, motion: kick}}
  - {never: {kick: {direction: own_goal, tolerance_deg: 90}}}
  - {always: {not_active: "*/Hold/*"}}
