# The 2012 goalie stands out of its goal: after the initial 2 s it walks back (badPos); once
# the scripted world has it at the goal line it tracks the ball (goodPos).
scenario: keeper walks back into its goal and tracks the ball
run: {behavior: ../../trees/nao2012_goalie.xml}
world:
  self: [-3.0, 0.5, 0.0]
  ball: [1.0, 0.0]
script:
  - {at: 4.0, set: {self: [-4.2, 0.0, 0.0]}}
mocks:
  - {skill: IsPenalized, kind: condition, result: "penalized and 'success' or 'failure'"}
  - {skill: HasFallen, kind: condition, result: "fallen and 'success' or 'failure'"}
  - {skill: AwayFromGoalPosition, kind: condition, result: "self_x > -4.0 + tolerance and 'success' or 'failure'"}
  - {skill: Stand, result: [RUNNING], motion: stand}
  - {skill: LookAround, result: [RUNNING]}
  - {skill: GoToGoalPosition, result: "self_x < -4.0 and 'success' or 'running'", motion: {walk_to: [-4.2, 0.0, 0.0]}}
  - {skill: TrackBall, result: [RUNNING]}
  - {skill: GetUp, result: [SUCCESS]}
duration: 6
expect:
  - {at: 1.0, state: {machine: Goalie, is: initial}}
  - {at: 3.0, state: {machine: Goalie, is: badPos}}
  - {at: 3.0, motion: walk_to}
  - {eventually: {after: 4.0, within: 4.5, state: {machine: Goalie, is: goodPos}}}
  - {always: {after: 4.5, not_active: "*/GoToGoalPosition"}}
