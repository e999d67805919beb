# An opponent is at the ball in front of our goal; the defender is next to it and leads.
# It clears (Clearing/ClearBall): it kicks the ball away, never back toward its own goal.
scenario: shipped defender clears when an opponent has the ball
run: {role: ../../roles/defender.yaml}
world:
  number: 2
  self: [-2.6, 0.0, 0.0]
  ball: [-2.37, 0.0]
  opponents: [[-2.2, 0.05, 3.14]]
duration: 1.5
expect:
  - {at: 0, active: "*/Clearing/*"}
  - {eventually: {within: 1.0, motion: kick}}
  - {never: {kick: {direction: own_goal, tolerance_deg: 90}}}
  - {always: {not_active: "*/PassOrKick/*"}}
