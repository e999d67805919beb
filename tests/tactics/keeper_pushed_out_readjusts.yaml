# The goalie is in position; at 3 s it is pushed 1 m out: AwayFromGoalPosition (tolerance
# 0.3 m, the machine's argument default) sends it back to badPos.
scenario: keeper pushed out of position goes back
run: {behavior: ../../trees/nao2012_goalie.xml}
world:
  self: [-4.2, 0.0, 0.0]
  ball: [0.0, 0.0]
script:
  - {at: 3.0, set: {self: [-3.2, 0.0, 0.0]}}
mocks:
  - {skill: IsPenalized, kind: condition, result: "penalized and 'success' or 'failure'"}
  - {skill: HasFallen, kind: condition, result: "fallen and 'success' or 'failure'"}
  - {skill: AwayFromGoalPosition, kind: condition, result: "self_x > -4.0 + tolerance and 'success' or 'failure'"}
  - {skill: Stand, result: [RUNNING], motion: stand}
  - {skill: LookAround, result: [RUNNING]}
  - {skill: GoToGoalPosition, result: "self_x < -4.0 and 'success' or 'running'", motion: {walk_to: [-4.2, 0.0, 0.0]}}
  - {skill: TrackBall, result: [RUNNING]}
  - {skill: GetUp, result: [SUCCESS]}
duration: 4
expect:
  - {at: 2.9, state: {machine: Goalie, is: goodPos}}
  - {eventually: {after: 3.0, within: 3.2, state: {machine: Goalie, is: badPos}}}
  - {mock: AwayFromGoalPosition, called: ">= 1", with: {tolerance: 0.3}}
