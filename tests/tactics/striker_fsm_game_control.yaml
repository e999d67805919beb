# StrikerFsm's common transitions in the GameController's order: in ready it walks to its
# kick-off pose, in set it waits looking at the ball, in playing it plays; penalized overrides
# everything and the robot does not move until the penalty ends.
scenario: striker_fsm follows the game states and the penalty
run: {role: ../../roles/striker_fsm.yaml}
world:
  number: 3
  self: [-3.0, 2.0, 0.0]
  ball: [0.0, 0.0]
  game_state: ready
script:
  - {at: 1.0, set: {game_state: set}}
  - {at: 2.0, set: {game_state: playing}}
  - {at: 3.0, set: {penalized: true}}
duration: 4
expect:
  - {always: {within: 0.9, state: {machine: StrikerFsm, is: ready}}}
  - {always: {within: 0.9, active: "*/WalkToKickoff"}}
  - {always: {after: 1.0, within: 1.9, state: {machine: StrikerFsm, is: waiting}}}
  - {never: {after: 1.0, within: 1.9, motion: walk}}
  - {always: {after: 2.0, within: 2.9, state: {machine: StrikerFsm, is: play}}}
  - {eventually: {after: 2.0, within: 2.9, motion: walk}}
  - {always: {after: 3.0, state: {machine: StrikerFsm, is: penalized}}}
  - {never: {after: 3.0, motion: walk}}
