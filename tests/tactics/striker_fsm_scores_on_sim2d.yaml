# A micro-match on sim2d with the real skills: the state-machine striker (roles/striker_fsm.yaml)
# gets behind the ball, adjusts and kicks; a still opponent stands beside the line of the shot.
# It must pass through approach, align and kick, and score.
scenario: striker_fsm scores on sim2d
run: {role: ../../roles/striker_fsm.yaml}
physics: sim2d
world:
  number: 3
  self: [1.5, 0.8, -0.6]
  ball: [2.5, 0.0]
  opponents: [[4.4, 1.2, 3.14]]
duration: 20
expect:
  - {eventually: {state: {machine: Attack, is: align}}}
  - {eventually: {state: {machine: Attack, is: kick}}}
  - {eventually: {within: 15, kick: {direction: goal, tolerance_deg: 15}}}
  - {eventually: {goal: scored}}
