# A micro-match on sim2d with the shipped striker and its real skills: from behind the ball
# 2 m before the goal it approaches, aligns and shoots; the goal falls.
scenario: shipped striker scores on sim2d
run: {role: ../../roles/striker.yaml}
physics: sim2d
seed: 2
world:
  number: 3
  self: [2.0, 0.4, 0.0]
  ball: [2.5, 0.0]
  opponents: [[4.0, 2.0, 3.14]]
duration: 10
expect:
  - {eventually: {within: 10, goal: scored}}
  - {eventually: {within: 8, kick: {direction: goal, tolerance_deg: 10}}}
