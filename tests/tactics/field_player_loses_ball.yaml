# The ball goes out of sight while the field player walks to it: once it is no longer known
# (ball.known_age, 1 s here) the machine returns to its initial state and the robot stands.
scenario: field player returns to initial when the ball is lost
run: {behavior: ../../trees/nao2012_field_player.xml}
params: {ball.known_age: 1.0}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.5, 0.0]
script:
  - {at: 3.0, set: {ball_seen: false}}
duration: 5
expect:
  - {at: 2.9, state: {machine: FieldPlayer, is: seeBall_far2}}
  - {at: 3.8, state: {machine: FieldPlayer, is: seeBall_far2}}
  - {eventually: {after: 3.9, within: 4.2, state: {machine: FieldPlayer, is: initial}}}
  - {at_end: {motion: special}}
