# The defender has the ball in its own half and a teammate stands free further up the field:
# it passes (PassOrKick/Pass) instead of kicking blindly forward.
scenario: shipped defender passes to a free teammate
run: {role: ../../roles/defender.yaml}
world:
  number: 2
  self: [-2.0, 0.0, 0.0]
  ball: [-1.77, 0.0]
  teammates: [[0.5, 1.5, 0.0]]
duration: 1.5
expect:
  - {eventually: {within: 1.0, active: "*/PassOrKick/*/Pass/*"}}
  - {always: {not_active: "*/KickForward/*"}}
  - {never: {kick: {direction: own_goal, tolerance_deg: 90}}}
