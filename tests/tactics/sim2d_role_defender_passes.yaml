# On sim2d the defender has the ball in its half and a free teammate further up on the left:
# it turns around the ball and passes toward the teammate (about 33° from the ball), not at
# the goal and never back toward its own goal.
scenario: shipped defender passes to a free teammate on sim2d
run: {role: ../../roles/defender.yaml}
physics: sim2d
world:
  number: 2
  self: [-2.0, 0.0, 0.0]
  ball: [-1.77, 0.0]
  teammates: [[0.5, 1.5, 3.14]]
duration: 6
expect:
  - {eventually: {within: 6, kick: {direction: 33, tolerance_deg: 20}}}
  - {never: {kick: {direction: own_goal, tolerance_deg: 90}}}
  - {never: {active: "*/KickForward/Kick"}}
