# The state-machine striker (trees/striker_fsm.xml) chases a ball 3.5 m from the opponent goal;
# at 1 s the ball goes out of sight. Once it is no longer known (ball.known_age, 0.5 s here)
# StrikerPlay's common transition sends it to search, and it scans for the ball.
scenario: striker_fsm goes to state search when the ball is lost
run: {role: ../../roles/striker_fsm.yaml}
params: {ball.known_age: 0.5}
world:
  self: [0.0, 0.0, 0.0]
  ball: [1.0, 0.0]
script:
  - {at: 1.0, set: {ball_seen: false}}
duration: 2.5
expect:
  - {at: 0.1, state: {machine: StrikerFsm, is: play}}
  - {always: {within: 1.4, state: {machine: StrikerPlay, is: attack}}}
  - {always: {within: 1.4, state: {machine: Attack, is: chase}}}
  - {always: {within: 1.4, active: "Attack/chase/ApproachBall"}}
  - {eventually: {after: 1.4, within: 1.6, state: {machine: StrikerPlay, is: search}}}
  - {always: {after: 1.6, active: "*/ScanForBall"}}
  - {always: {after: 1.6, not_active: "*/ApproachBall"}}
