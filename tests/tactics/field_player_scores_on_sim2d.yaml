# The 2012 NAO field player plays on sim2d with the real skills: after localizing it walks to a
# ball 1.5 m ahead through its distance bands, reaches it, kicks toward the opponent goal and
# scores.
scenario: field player scores on sim2d
run: {behavior: ../../trees/nao2012_field_player.xml}
physics: sim2d
world:
  number: 3
  self: [1.0, 0.3, 0.0]
  ball: [2.5, 0.0]
duration: 20
expect:
  - {always: {within: 1.9, state: {machine: FieldPlayer, is: initial}}}
  - {eventually: {state: {machine: FieldPlayer, is: seeBall_far3}}}
  - {eventually: {state: {machine: FieldPlayer, is: atBall}}}
  - {eventually: {state: {machine: FieldPlayer, is: kick}}}
  - {eventually: {goal: scored}}
