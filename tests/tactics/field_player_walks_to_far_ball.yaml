# The 2012 NAO field player (trees/nao2012_field_player.xml) on the real skills: after the
# initial 2 s it sees a ball 2.5 m away and walks to it (seeBall_far2: closer than 3 m but not
# 2 m). The scripted world does not move the robot, so it stays in that band.
scenario: field player walks to a far ball
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.5, 0.0]
duration: 4
expect:
  - {at: 1.0, state: {machine: FieldPlayer, is: initial}}
  - {always: {within: 1.9, motion: special}}
  - {eventually: {after: 2.0, within: 2.5, state: {machine: FieldPlayer, is: seeBall_far2}}}
  - {always: {after: 2.5, state: {machine: FieldPlayer, is: seeBall_far2}}}
  - {always: {after: 2.5, active: "seeBall_far2/ApproachBall"}}
  - {at_end: {motion: walk}}
  - {never: {state: {machine: FieldPlayer, is: kick}}}
