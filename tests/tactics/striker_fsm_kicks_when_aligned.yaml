# The ball lies in reach in front of the state-machine striker, 1.8 m from the opponent goal (in
# shooting range): Attack goes approach -> align -> kick and kicks toward the goal. The kick
# lock: although the ball is then moved away, the kick state is only left when the Kick skill
# ends (the ball farther than ball.kick_lock_release, 1 m); then it goes through chase (the
# hub after a kick) back to approach.
scenario: striker_fsm kicks when aligned in range
run: {role: ../../roles/striker_fsm.yaml}
world:
  self: [2.5, 0.0, 0.0]
  ball: [2.72, 0.0]
script:
  - {at: 0.5, set: {ball: [2.9, 0.3]}}
  - {at: 1.0, set: {ball: [4.0, 0.0]}}
duration: 1.5
expect:
  - {eventually: {within: 0.2, state: {machine: Attack, is: align}}}
  - {eventually: {within: 0.3, state: {machine: Attack, is: kick}}}
  - {eventually: {within: 0.3, kick: {direction: goal, tolerance_deg: 5}}}
  - {never: {within: 1.0, state: {machine: Attack, is: chase}}}
  - {always: {after: 0.3, within: 0.95, state: {machine: Attack, is: kick}}}
  - {eventually: {after: 1.0, within: 1.15, state: {machine: Attack, is: approach}}}
