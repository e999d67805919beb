# The kick lock: once the striker's kick has started, a ball that moves a little (out of the
# alignment tolerance but still near) does not make it re-align; the kick command stays on,
# latched in its first direction (straight at the goal centre from the first ball position).
scenario: shipped striker's kick lock holds while the ball is near
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [2.8, 0.0, 0.0]
  ball: [3.03, 0.0]
script:
  - {at: 0.1, set: {ball: [3.05, 0.07]}}
duration: 0.6
expect:
  - {at: 0.05, active: "*/Shoot/Kick"}
  - {always: {after: 0.1, within: 0.5, active: "*/Shoot/Kick"}}
  - {always: {after: 0.1, within: 0.5, not_active: "*/AlignToKick"}}
  - {always: {within: 0.5, kick: {direction: 0, tolerance_deg: 0.5}}}
