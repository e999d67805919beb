# A fallen striker gets up before it plays: with the ball at its feet it commands the get-up
# motion, not a kick; once up it shoots.
scenario: shipped striker stands up before it kicks
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [2.8, 0.0, 0.0]
  ball: [3.03, 0.0]
  fallen: true
script:
  - {at: 1.0, set: {fallen: false}}
duration: 2
expect:
  - {always: {within: 0.95, motion: special}}
  - {always: {within: 0.95, active: "*/Fallen/CheckAndStandUp"}}
  - {never: {within: 0.95, motion: kick}}
  - {eventually: {after: 1.0, within: 1.5, kick: {direction: goal, tolerance_deg: 10}}}
