# The goalie is in position; at 3 s it is pushed 1 m out: its away-from-position condition
# (tolerance 0.3 m, the machine's argument default) sends it back to badPos, where WalkToPose
# walks it home. The scripted world does not move it, so it stays there.
scenario: keeper pushed out of position goes back
run: {behavior: ../../trees/nao2012_goalie.xml}
world:
  self: [-4.2, 0.0, 0.0]
  ball: [0.0, 0.0]
script:
  - {at: 3.0, set: {self: [-3.2, 0.0, 0.0]}}
duration: 4
expect:
  - {at: 2.9, state: {machine: Goalie, is: goodPos}}
  - {at: 2.9, motion: stand}
  - {eventually: {after: 3.0, within: 3.1, state: {machine: Goalie, is: badPos}}}
  - {always: {after: 3.1, state: {machine: Goalie, is: badPos}}}
  - {at_end: {motion: walk}}
