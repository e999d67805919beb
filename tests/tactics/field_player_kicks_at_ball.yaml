# The ball lies at the field player's feet: after the initial state it goes through the
# approach bands to atBall (ApproachBall succeeds: in reach, facing the goal) and kicks toward
# the opponent goal with the real Kick; the kick lock ends after ball.kick_lock_time and the
# machine starts over in its initial state.
scenario: field player kicks a ball at its feet
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [1.0, 0.0, 0.0]
  ball: [1.2, 0.0]
duration: 4
expect:
  - {eventually: {within: 3.0, state: {machine: FieldPlayer, is: atBall}}}
  - {eventually: {within: 3.0, state: {machine: FieldPlayer, is: kick}}}
  - {eventually: {within: 3.0, kick: {direction: goal, tolerance_deg: 5}}}
  - {eventually: {after: 3.0, state: {machine: FieldPlayer, is: initial}}}
