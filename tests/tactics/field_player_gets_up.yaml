# The field player falls at 2.5 s: the common transition forces the fallen state, the real
# CheckAndStandUp commands the get-up while the robot lies (the scripted world stands it up
# again at 2.6 s), and then the machine starts over in its initial state.
scenario: fallen field player gets up and starts over
run: {behavior: ../../trees/nao2012_field_player.xml}
rate: 10
world:
  self: [0.0, 0.0, 0.0]
  ball: [3.5, 0.0]
script:
  - {at: 2.5, set: {fallen: true}}
  - {at: 2.6, set: {fallen: false}}
duration: 4
expect:
  - {at: 2.4, state: {machine: FieldPlayer, is: seeBall_far1}}
  - {at: 2.5, state: {machine: FieldPlayer, is: fallen}}
  - {at: 2.5, motion: special}
  - {at: 2.5, not_active: "*/ApproachBall"}
  - {eventually: {after: 2.6, within: 2.8, state: {machine: FieldPlayer, is: initial}}}
