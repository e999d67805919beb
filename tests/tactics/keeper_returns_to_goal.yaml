# The 2012 goalie stands out of its goal: after the initial 2 s it walks back (badPos, the
# real WalkToPose); once the scripted world has it at its goal position it stays and tracks the
# ball (goodPos).
scenario: keeper walks back into its goal and tracks the ball
run: {behavior: ../../trees/nao2012_goalie.xml}
world:
  self: [-3.0, 0.5, 0.0]
  ball: [1.0, 0.0]
script:
  - {at: 4.0, set: {self: [-4.2, 0.0, 0.0]}}
duration: 6
expect:
  - {at: 1.0, state: {machine: Goalie, is: initial}}
  - {at: 3.0, state: {machine: Goalie, is: badPos}}
  - {at: 3.0, motion: walk}
  - {eventually: {after: 4.0, within: 4.2, state: {machine: Goalie, is: goodPos}}}
  - {always: {after: 4.2, not_active: "*/WalkToPose"}}
  - {always: {after: 4.2, active: "goodPos/LookAtBall"}}
